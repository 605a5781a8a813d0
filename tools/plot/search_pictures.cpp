#include "plot/search_pictures.hpp"

#include "plot/scene_picture.hpp"
#include "plot/text_format.hpp"
#include "scene/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace segman::plot {

// ---- LOG picture ----

namespace {

std::string round_count(std::size_t rounds) {
  return "the dump holds " + std::to_string(rounds) + (rounds == 1 ? " round" : " rounds");
}

}  // namespace

SelectedLog select_log(const SearchDump& dump, const LogSelection& selection,
                       const std::string& file) {
  if (selection.search < 0 || selection.search >= static_cast<int>(dump.searches.size()))
    throw InputError(file, "--search-index", round_count(dump.searches.size()));
  SelectedLog selected;
  selected.search = &dump.searches[selection.search];
  // Only LOGs whose regions were recorded can be drawn.
  const auto wanted = [&](const DumpLog& log) {
    return log.has_regions && (selection.object.empty() || log.object == selection.object);
  };
  const auto has_log = [&](const DumpNode& node) {
    return std::any_of(node.logs.begin(), node.logs.end(), wanted);
  };
  for (const DumpNode& node : selected.search->nodes)
    if (selection.node_id ? node.id == *selection.node_id : has_log(node)) selected.node = &node;
  const std::string round = "rounds[" + std::to_string(selection.search) + "]";
  if (!selected.node) {
    if (selection.node_id)
      throw InputError(file, "--node",
                       round + " has no node with id " + std::to_string(*selection.node_id));
    if (!selection.object.empty())
      throw InputError(file, "--object",
                       "no node of " + round + " has a LOG of " + selection.object +
                           " with polygons");
    throw InputError(file, round + ".nodes",
                     "no node has a LOG with polygons (recorded for the relocations of "
                     "expanded nodes)");
  }
  for (const DumpLog& log : selected.node->logs)
    if (!selected.log && wanted(log)) selected.log = &log;
  if (!selected.log)
    throw InputError(file, selection.object.empty() ? "--node" : "--object",
                     "node " + std::to_string(selected.node->id) + " has no LOG with polygons" +
                         (selection.object.empty() ? "" : " of " + selection.object));
  return selected;
}

namespace {

/// Paints each region (outer ring and holes, even-odd) on its own, so that regions which
/// overlap each other add up instead of cancelling out; nothing outside `window`.
void fill_regions(Drawing& d, const std::vector<DumpRegion>& regions, Rgba colour,
                  const std::function<Vec2(const Vec2&)>& to_pixel, const ClipRect& window) {
  for (const DumpRegion& region : regions) {
    std::vector<Polygon> rings;
    const auto ring = [&](const std::vector<Vec2>& points) {
      Polygon pixels;
      for (const Vec2& p : points) pixels.push_back(to_pixel(p));
      if (pixels.size() >= 3) rings.push_back(std::move(pixels));
    };
    ring(region.outer);
    for (const auto& hole : region.holes) ring(hole);
    d.fill_even_odd(std::move(rings), colour, window);
  }
}

/// The scene's configuration at a node: the initial one with the bodies the round knows of
/// where it found them, then the node's agent and subset. (The dump does not record bodies no
/// tree of the run holds, such as the goal object: those are drawn where the task puts them.)
Configuration node_configuration(const Scene& scene, const DumpSearch& search,
                                 const DumpNode& node) {
  Configuration x = scene.initial_configuration();
  x.agent = node.configuration.agent;
  const auto put = [&](const std::map<std::string, Vec2>& bodies) {
    for (const auto& [name, position] : bodies) {
      const int index = scene.body_index(name);
      if (index < 0)
        throw InputError("--scene", "",
                         "task " + quote(scene.task) + " has no body " + quote(name) +
                             " (named by the search dump)");
      x.bodies[index] = position;
    }
  };
  put(search.start_bodies);
  put(node.configuration.bodies);
  return x;
}

void candidate_dot(Drawing& d, const Vec2& centre, bool feasible, const LogStyle& style) {
  d.fill_convex(disc(centre, style.candidate_radius_px + 1.0, 16), style.candidate_outline);
  d.fill_convex(disc(centre, style.candidate_radius_px, 16),
                feasible ? style.candidate : style.infeasible_candidate);
}

std::string area_text(const char* name, double area) {
  return std::string(name) + " " + format_number(area, 2) + " m\u00B2";
}

}  // namespace

Drawing log_picture(const SearchDump& dump, const SelectedLog& selected, const Scene* scene,
                    const PlotParameters& parameters, const Fonts& fonts) {
  const LogStyle& style = parameters.log;
  const DumpNode& node = *selected.node;
  const DumpLog& log = *selected.log;
  const Rgba ink = parameters.text.colour;

  PlotParameters scene_parameters = parameters;
  scene_parameters.scene.pixels_per_metre = style.scene_pixels_per_metre;
  ScenePictureOptions untitled;
  untitled.title = false;
  const std::optional<SceneFrame> scene_frame =
      scene ? std::optional(scene_picture_frame(*scene, scene_parameters.scene, untitled))
            : std::nullopt;

  const Vec2 window_size = log.window_max - log.window_min;
  const int log_w = std::max(1, static_cast<int>(std::lround(window_size.x() * style.pixels_per_metre)));
  const int log_h = std::max(1, static_cast<int>(std::lround(window_size.y() * style.pixels_per_metre)));
  const int scene_w = scene_frame ? scene_frame->width() + style.gap_px : 0;
  const int panels_h = std::max(log_h, scene_frame ? scene_frame->height() : 0);

  // Header: what is drawn, then its figures.
  const DumpTree& tree = selected.search->trees[node.tree];
  std::string title = "LOG of " + log.object + " \u00B7 node " + std::to_string(node.id) +
                      " \u00B7 tree " + object_set_label(tree.object_set);
  if (!dump.task.empty()) title += " \u00B7 " + dump.task;
  if (dump.seed) title += ", seed " + std::to_string(*dump.seed);
  if (dump.searches.size() > 1) {
    const auto index = selected.search - dump.searches.data();
    title += " \u00B7 round " + std::to_string(index + 1) + " of " +
             std::to_string(dump.searches.size());
  }
  std::vector<std::string> figures;
  if (log.purpose == "subgoals")
    figures.push_back("around its position (subgoals)");
  else if (log.purpose == "score")
    figures.push_back("around its initial position (S_x)");
  for (const std::string& a : {area_text("red", log.red_area), area_text("green", log.green_area),
                               area_text("blue", log.blue_area)})
    figures.push_back(a);
  if (node.configuration_score)
    figures.push_back("node S_x " + format_number(*node.configuration_score, 3));
  figures.push_back("S(n) " + format_number(node.score, 3));
  const auto feasible = std::count_if(log.candidates.begin(), log.candidates.end(),
                                      [](const DumpCandidate& c) { return c.feasible; });
  const auto kept = std::count_if(log.candidates.begin(), log.candidates.end(),
                                  [](const DumpCandidate& c) { return c.child >= 0; });
  figures.push_back(std::to_string(log.candidates.size()) + " candidates, " +
                    std::to_string(feasible) + " feasible, " + std::to_string(kept) + " kept");
  std::string second;
  for (const std::string& f : figures) second += (second.empty() ? "" : " \u00B7 ") + f;
  const double swatch = style.font_px;
  const std::vector<std::pair<Rgba, std::string>> legend = {
      {style.red, "objects"},
      {style.green, "free space"},
      {style.blue, "o_set path, initial positions of o_set and agent"},
      {style.candidate, "subgoal candidates"},
      {style.infeasible_candidate, "infeasible"}};
  double legend_w = 0.0;
  for (const auto& entry : legend)
    legend_w += swatch + 5.0 + fonts.width(entry.second, style.font_px) + 18.0;

  // Wide enough for the panels, the header and the legend.
  const int legend_h = static_cast<int>(2.0 * style.font_px);
  const double text_w = std::max({fonts.width(title, style.font_px + 2, true),
                                  fonts.width(second, style.font_px), legend_w - 18.0});
  const int width = std::max({2 * style.margin_px + scene_w + log_w, style.min_width_px,
                              2 * style.margin_px + static_cast<int>(std::ceil(text_w))});
  const int height = style.margin_px + style.header_px + panels_h + legend_h + style.margin_px;
  Drawing d(width, height, Rgba::hex(0xFFFFFF));
  const double top = style.margin_px + style.header_px;
  d.text(title, Vec2(style.margin_px, style.margin_px + 0.3 * style.header_px), style.font_px + 2,
         ink, HAlign::Left, VAlign::Middle, true);
  d.text(second, Vec2(style.margin_px, style.margin_px + 0.75 * style.header_px), style.font_px,
         ink, HAlign::Left, VAlign::Middle);

  // Scene panel: the node's configuration, the window, the relocation that made the node.
  if (scene) {
    SceneFrame frame(*scene, style.scene_pixels_per_metre, 0);
    Drawing panel(frame.width(), frame.height(), parameters.scene.floor);
    const SceneDrawer draw(*scene, frame, scene_parameters.scene);
    draw.configuration(panel, node_configuration(*scene, *selected.search, node));
    if (node.relocation) {
      const int body = scene->body_index(node.relocation->object);
      draw.move_arrow(panel, BodyMove{body, body == scene->goal_object_index(),
                                      node.relocation->from, node.relocation->to});
    }
    draw.world_rectangle(panel, log.window_min, log.window_max, style.window_outline_px,
                         style.window_outline);
    d.append(panel, Vec2(style.margin_px, top));
  }

  // LOG panel: the window green (green is the window minus red and blue), the recorded green,
  // blue and red regions, candidates, outline.
  const Vec2 origin(style.margin_px + scene_w, top);
  const auto to_pixel = [&](const Vec2& p) -> Vec2 {
    return origin + Vec2((p.x() - log.window_min.x()) * style.pixels_per_metre,
                         (log.window_max.y() - p.y()) * style.pixels_per_metre);
  };
  d.fill_convex(rectangle(origin, origin + Vec2(log_w, log_h)), style.green);
  // Clipped to the window: a dump's regions should lie inside it, but need not.
  const ClipRect window{origin, origin + Vec2(log_w, log_h)};
  fill_regions(d, log.green, style.green, to_pixel, window);
  fill_regions(d, log.blue, style.blue, to_pixel, window);
  fill_regions(d, log.red, style.red, to_pixel, window);
  for (const DumpCandidate& c : log.candidates)
    candidate_dot(d, to_pixel(c.subgoal), c.feasible, style);
  d.stroke(rectangle(origin, origin + Vec2(log_w, log_h)), 1.0, style.window_outline, true);

  // Legend under the panels.
  const double legend_y = top + panels_h + 0.5 * legend_h;
  double x = style.margin_px;
  for (const auto& [colour, label] : legend) {
    const Vec2 c(x + 0.5 * swatch, legend_y);
    if (colour == style.candidate || colour == style.infeasible_candidate) {
      candidate_dot(d, c, colour == style.candidate, style);
    } else {
      d.fill_convex(rectangle(c - Vec2::Constant(0.5 * swatch), c + Vec2::Constant(0.5 * swatch)),
                    colour);
    }
    d.text(label, Vec2(x + swatch + 5.0, legend_y), style.font_px, ink, HAlign::Left,
           VAlign::Middle);
    x += swatch + 5.0 + fonts.width(label, style.font_px) + 18.0;
  }
  return d;
}

// ---- forest picture ----

namespace {

std::string tree_detail(const DumpTree& tree) {
  std::string detail;
  if (tree.batch) detail = "batch " + std::to_string(*tree.batch);
  if (tree.cluster)
    detail += (detail.empty() ? "" : " \u00B7 ") + std::string("cluster ") +
              std::to_string(*tree.cluster);
  return detail;
}

}  // namespace

ForestLayout forest_layout(const DumpSearch& search, const ForestStyle& style, const Fonts& fonts) {
  const std::size_t n = search.nodes.size();
  std::vector<std::vector<int>> children(n);
  std::vector<int> depth(n, 0);
  // Only links inside a tree shape it; a node whose parent lies in another tree is a root here.
  const auto in_tree_parent = [&](int i) {
    const int parent = search.nodes[i].parent;
    return parent >= 0 && search.nodes[parent].tree == search.nodes[i].tree ? parent : -1;
  };
  for (std::size_t i = 0; i < n; ++i)
    if (const int parent = in_tree_parent(static_cast<int>(i)); parent >= 0)
      children[parent].push_back(static_cast<int>(i));
  int max_depth = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // The reader guarantees parent chains end at a root.
    for (int at = in_tree_parent(static_cast<int>(i)); at >= 0; at = in_tree_parent(at)) ++depth[i];
    max_depth = std::max(max_depth, depth[i]);
  }

  ForestLayout layout;
  layout.node_centres.assign(n, Vec2::Zero());
  const double label_top = style.margin_px + style.header_px;
  const double first_row = label_top + style.tree_label_px + style.node_radius_px;
  double x = style.margin_px;
  for (std::size_t t = 0; t < search.trees.size(); ++t) {
    // Depth-first from the tree's roots: leaves take consecutive slots.
    double slot = 0.0;
    std::function<double(int)> place = [&](int i) -> double {
      double cx = 0.0;
      if (children[i].empty()) {
        cx = (slot + 0.5) * style.sibling_spacing_px;
        slot += 1.0;
      } else {
        const double first = place(children[i].front());
        double last = first;
        for (std::size_t k = 1; k < children[i].size(); ++k) last = place(children[i][k]);
        cx = 0.5 * (first + last);
      }
      layout.node_centres[i] = Vec2(cx, first_row + depth[i] * style.level_spacing_px);
      return cx;
    };
    for (std::size_t i = 0; i < n; ++i)
      if (search.nodes[i].tree == static_cast<int>(t) && in_tree_parent(static_cast<int>(i)) < 0)
        place(static_cast<int>(i));
    const DumpTree& tree = search.trees[t];
    const double label_w = std::max(fonts.width(object_set_label(tree.object_set), style.font_px, true),
                                    fonts.width(tree_detail(tree), style.font_px));
    const double tree_w = std::max({slot * style.sibling_spacing_px, label_w + 12.0,
                                    2.0 * style.node_radius_px + 12.0});
    // Centre the nodes under the label when the label is the wider of the two.
    const double shift = x + 0.5 * (tree_w - slot * style.sibling_spacing_px);
    for (std::size_t i = 0; i < n; ++i)
      if (search.nodes[i].tree == static_cast<int>(t)) layout.node_centres[i].x() += shift;
    layout.tree_centres.push_back(x + 0.5 * tree_w);
    x += tree_w + style.tree_gap_px;
  }
  layout.width = std::max(static_cast<int>(std::ceil(x - style.tree_gap_px + style.margin_px)),
                          style.min_width_px);
  layout.height = static_cast<int>(std::ceil(first_row + max_depth * style.level_spacing_px +
                                             style.node_radius_px + style.margin_px +
                                             2.5 * style.score_font_px));  // labels under it
  return layout;
}

Drawing forest_picture(const SearchDump& dump, int search_index, const PlotParameters& parameters,
                       const Fonts& fonts, const std::string& file) {
  if (search_index < 0 || search_index >= static_cast<int>(dump.searches.size()))
    throw InputError(file, "--search-index", round_count(dump.searches.size()));
  const DumpSearch& search = dump.searches[search_index];
  const ForestStyle& style = parameters.forest;
  const ForestLayout layout = forest_layout(search, style, fonts);
  const Rgba ink = parameters.text.colour;

  double low = 0.0, high = 1.0;
  if (!search.nodes.empty()) {
    const auto [lo, hi] = std::minmax_element(search.nodes.begin(), search.nodes.end(),
                                              [](const DumpNode& a, const DumpNode& b) {
                                                return a.score < b.score;
                                              });
    low = lo->score;
    high = hi->score;
  }
  const auto score_colour = [&](double score) {
    return mix(style.low_score, style.high_score, high > low ? (score - low) / (high - low) : 1.0);
  };

  // Header: title and the colour scale of the node score.
  int expanded = 0;
  for (const DumpNode& node : search.nodes) expanded += node.expanded ? 1 : 0;
  std::string title = "Forest of o_set trees";
  if (!dump.task.empty()) title += " \u00B7 " + dump.task;
  if (dump.seed) title += ", seed " + std::to_string(*dump.seed);
  if (dump.searches.size() > 1)
    title += " \u00B7 round " + std::to_string(search_index + 1) + " of " +
             std::to_string(dump.searches.size());
  title += " \u00B7 " + std::to_string(search.nodes.size()) + " nodes, " +
           std::to_string(expanded) + " expanded";
  if (!search.outcome.empty()) title += " \u00B7 " + search.outcome;
  if (!search.blocked.empty()) title += " \u00B7 blocked: " + search.blocked;
  const std::string scale_label = "node score S(n) (eq. 2): " + format_number(low, 3);
  const std::string high_label = format_number(high, 3) +
                                 "   heavy rim: expanded   red: solution and its branch"
                                 "   under a node: the object it moved, visits V";
  const int steps = style.score_scale_steps;
  const double scale_w = style.score_scale_width_px;
  // Wide enough for the header as well as for the trees.
  const double header_w = std::max(fonts.width(title, style.font_px + 3, true),
                                   fonts.width(scale_label, style.font_px) + scale_w + 12.0 +
                                       fonts.width(high_label, style.font_px));
  Drawing d(std::max(layout.width, static_cast<int>(std::ceil(header_w)) + 2 * style.margin_px),
            layout.height, Rgba::hex(0xFFFFFF));
  d.text(title, Vec2(style.margin_px, style.margin_px + 0.25 * style.header_px), style.font_px + 3,
         ink, HAlign::Left, VAlign::Middle, true);
  const double scale_y = style.margin_px + 0.7 * style.header_px;
  double x = style.margin_px;
  d.text(scale_label, Vec2(x, scale_y), style.font_px, ink, HAlign::Left, VAlign::Middle);
  x += fonts.width(scale_label, style.font_px) + 6.0;
  for (int k = 0; k < steps; ++k) {
    const double f = (k + 0.5) / steps;
    d.fill_convex(rectangle(Vec2(x + k * scale_w / steps, scale_y - 6.0),
                            Vec2(x + (k + 1) * scale_w / steps, scale_y + 6.0)),
                  mix(style.low_score, style.high_score, f));
  }
  x += scale_w + 6.0;
  d.text(high_label, Vec2(x, scale_y), style.font_px, ink, HAlign::Left, VAlign::Middle);

  // Tree labels.
  for (std::size_t t = 0; t < search.trees.size(); ++t) {
    const double label_y = style.margin_px + style.header_px + 0.3 * style.tree_label_px;
    d.text(object_set_label(search.trees[t].object_set), Vec2(layout.tree_centres[t], label_y),
           style.font_px, ink, HAlign::Centre, VAlign::Middle, true);
    d.text(tree_detail(search.trees[t]),
           Vec2(layout.tree_centres[t], label_y + 1.3 * style.font_px), style.font_px, ink,
           HAlign::Centre, VAlign::Middle);
  }

  // The solution's branch: the solution nodes and all their ancestors.
  std::vector<bool> on_solution(search.nodes.size(), false);
  for (std::size_t i = 0; i < search.nodes.size(); ++i)
    if (search.nodes[i].solution)
      for (int at = static_cast<int>(i); at >= 0; at = search.nodes[at].parent) on_solution[at] = true;

  // Edges, then nodes over them.
  for (std::size_t i = 0; i < search.nodes.size(); ++i) {
    const int parent = search.nodes[i].parent;
    if (parent < 0) continue;
    const Vec2 a = layout.node_centres[parent], b = layout.node_centres[i];
    const bool solution_edge = on_solution[i];
    d.stroke({a, b}, solution_edge ? style.solution_width_px : style.edge_width_px,
             solution_edge ? style.solution : style.edge);
  }
  for (std::size_t i = 0; i < search.nodes.size(); ++i) {
    const DumpNode& node = search.nodes[i];
    const Vec2 c = layout.node_centres[i];
    const double rim =
        node.expanded || node.solution ? style.expanded_outline_px : style.outline_px;
    const Rgba rim_colour = node.solution ? style.solution
                            : node.expanded ? style.expanded_outline
                                            : style.node_outline;
    d.fill_convex(disc(c, style.node_radius_px + rim, 40), rim_colour);
    const Rgba fill = score_colour(node.score);
    d.fill_convex(disc(c, style.node_radius_px, 40), fill);
    // Dark text on light nodes, white on dark ones (Rec. 601 luma).
    const double luma = 0.299 * fill.r + 0.587 * fill.g + 0.114 * fill.b;
    d.text(format_number(node.score, 2), c, style.score_font_px,
           luma < 128.0 ? Rgba::hex(0xFFFFFF) : ink, HAlign::Centre, VAlign::Middle);
    // Under the node the object whose relocation made it, then the visit count V_n, each on
    // white so that the edges to its children do not run through the text.
    double below = style.node_radius_px + rim + 2.0;
    const auto label = [&](const std::string& text, Rgba colour) {
      const double half = 0.5 * fonts.width(text, style.score_font_px) + 2.0;
      d.fill_convex(rectangle(c + Vec2(-half, below), c + Vec2(half, below + 1.2 * style.score_font_px)),
                    Rgba::hex(0xFFFFFF));
      d.text(text, c + Vec2(0.0, below), style.score_font_px, colour, HAlign::Centre, VAlign::Top);
      below += 1.25 * style.score_font_px;
    };
    if (node.relocation) label(node.relocation->object, style.edge);
    if (node.visits) label("V=" + std::to_string(*node.visits), ink);
  }
  return d;
}

}  // namespace segman::plot
