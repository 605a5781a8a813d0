// Every constant of the pictures in one place: colours (the paper's Fig. 5 and Fig. 6 palette),
// scales, line widths, fonts and chart layout. Nothing in tools/plot/ hard-codes a style value;
// pass a modified PlotParameters to change the look (e.g. a larger pixels_per_metre).
//
// Sizes are in metres when they belong to the world (arrow widths, outlines: a picture at twice
// the scale looks the same, only sharper) and in pixels of the final image when they belong to
// the page (fonts, margins, the thin agent path).
#pragma once

#include "plot/colour.hpp"

#include <string>
#include <vector>

namespace segman::plot {

/// How a Drawing becomes pixels.
struct RenderParameters {
  /// Anti-aliasing: the picture is rasterised at this many samples per pixel along each axis and
  /// box-filtered down (OSMesa's default framebuffer has no multisampling). 3 gives 9 coverage
  /// levels per edge pixel; 4 costs 16/9 as much for a barely visible gain.
  int supersampling = 3;
};

/// The text font: DejaVu Sans through FreeType (Debian package fonts-dejavu-core).
struct TextStyle {
  std::string font_directory = "/usr/share/fonts/truetype/dejavu";
  std::string regular_font = "DejaVuSans.ttf";
  std::string bold_font = "DejaVuSans-Bold.ttf";
  Rgba colour = Rgba::hex(0x1A1A1A);
};

/// A scene seen from above, and a plan on it (paper Fig. 6: "Green arrows indicate o_goal
/// movements, whereas turquoise arrows represent the relocation of objects o in O"; Sec. V:
/// "The agent's (yellow cylinder) task is to place the goal object (blue square) in the goal
/// position (red square), interacting with movable objects (white squares)"; walls brown).
struct SceneStyle {
  /// The exact metric scale of a scene picture: the 4.1 m arena is 410 px wide at 100.
  double pixels_per_metre = 100.0;

  Rgba floor = Rgba::hex(0xD8D8D4);
  Rgba wall = Rgba::hex(0x8B5A2B);
  Rgba wall_outline = Rgba::hex(0x5A3818);
  Rgba obstacle = Rgba::hex(0xFFFFFF);
  Rgba obstacle_outline = Rgba::hex(0x2A2A2A);
  Rgba goal_object = Rgba::hex(0x1F4FD6);
  Rgba goal_object_outline = Rgba::hex(0x0E2A80);
  Rgba goal = Rgba::hex(0xE0201B);
  Rgba agent = Rgba::hex(0xF5CC00);
  Rgba agent_outline = Rgba::hex(0x6B5600);
  /// A multi-object scene colours goal object k with entry k (cycled) and its goal alike, mixed
  /// with white by goal_tint; a single-object scene keeps goal_object and goal.
  std::vector<Rgba> goal_objects{Rgba::hex(0x1F4FD6), Rgba::hex(0xC0288A), Rgba::hex(0xE07A10),
                                 Rgba::hex(0x6B3FA0), Rgba::hex(0x118C7E), Rgba::hex(0x8A6D0B)};
  double goal_tint = 0.35;
  Rgba goal_object_move = Rgba::hex(0x22B022);  ///< green arrows (Fig. 6)
  Rgba obstacle_relocation = Rgba::hex(0x1CC8C8);  ///< turquoise arrows (Fig. 6)
  Rgba arrow_outline = Rgba::hex(0x103010, 200);
  Rgba agent_path = Rgba::hex(0x6E5A00, 190);

  /// Outline of bodies, walls and the agent, in metres, but never thinner than min_outline_px.
  double outline_width_m = 0.012;
  double min_outline_px = 0.8;
  /// Arrows of a plan: shaft width, head length and head width (metres).
  double arrow_shaft_width_m = 0.04;
  double arrow_head_length_m = 0.14;
  double arrow_head_width_m = 0.14;
  /// A head never takes more than this fraction of a short arrow.
  double arrow_head_max_fraction = 0.6;
  double arrow_outline_px = 1.0;
  /// "the agent's path thin": a page-size line, whatever the scale.
  double agent_path_width_px = 1.4;
  /// Opacity of the bodies and the agent drawn at their initial positions under a plan.
  double ghost_opacity = 0.3;

  /// Polygon resolution of rounded corners and discs.
  int corner_segments_per_quarter = 6;
  int disc_segments = 48;

  /// The title band above the arena (task, planner, seed, time, PnP).
  double title_font_px = 15.0;
  int title_band_px = 28;
  Rgba title_background = Rgba::hex(0xFFFFFF);
};

/// All tasks in one image like Fig. 6: per band of `columns` tasks, a row of initial
/// configurations above a row of final plans.
struct MontageStyle {
  double pixels_per_metre = 45.0;
  int columns = 8;
  int gap_px = 10;
  int margin_px = 14;
  int row_label_px = 24;    ///< left column holding the vertical "initial" / "plan" labels
  double task_font_px = 13.0;
  double caption_font_px = 11.5;
  double title_font_px = 18.0;
  int label_band_px = 20;   ///< task name above each initial panel
  int caption_band_px = 32; ///< result caption (two lines) under each plan panel
  int title_band_px = 34;
  Rgba background = Rgba::hex(0xFFFFFF);
  Rgba unsolved_veil = Rgba::hex(0xFFFFFF, 150);
};

/// Grouped bar charts of the results (Table I: time, solved %, PnP count).
struct ChartStyle {
  int height_px = 560;
  int min_width_px = 900;
  int group_width_px = 92;  ///< one task
  int margin_left_px = 86;
  int margin_right_px = 24;
  int margin_top_px = 84;   ///< title and legend
  int margin_bottom_px = 62;  ///< task names (two lines) and category labels
  /// Part of a group's width covered by its bars (the rest separates the tasks).
  double bars_fraction = 0.78;

  double title_font_px = 17.0;
  double axis_label_font_px = 14.0;
  double tick_font_px = 12.0;
  double group_font_px = 12.0;
  double legend_font_px = 13.0;
  double value_font_px = 10.0;  ///< values printed above bars (solved %, PnP)

  Rgba background = Rgba::hex(0xFFFFFF);
  Rgba axis = Rgba::hex(0x333333);
  Rgba grid = Rgba::hex(0xDADADA);
  Rgba minor_grid = Rgba::hex(0xEFEFEF);
  Rgba error_bar = Rgba::hex(0x1A1A1A);
  /// Range whiskers (Bar::range), told apart from the error bars by colour.
  Rgba range_bar = Rgba::hex(0xB2182B);
  Rgba sample_dot = Rgba::hex(0x111111, 150);
  Rgba missing_mark = Rgba::hex(0x8A8A8A);
  Rgba category_separator = Rgba::hex(0x9A9A9A);
  /// One colour per planner (ours); the paper's figures of the same planner use the same hue
  /// mixed with white by paper_tint.
  std::vector<Rgba> palette = {Rgba::hex(0x1F77B4), Rgba::hex(0xFF7F0E), Rgba::hex(0x2CA02C),
                               Rgba::hex(0xD62728), Rgba::hex(0x9467BD), Rgba::hex(0x8C564B)};
  double paper_tint = 0.55;

  double axis_width_px = 1.2;
  double grid_width_px = 1.0;
  double error_width_px = 1.3;
  double error_cap_px = 7.0;
  double sample_dot_radius_px = 2.0;
  /// Sample dots spread over this part of their bar's width, so equal values stay visible.
  double sample_spread_fraction = 0.6;
  double tick_length_px = 4.0;
  double tick_label_gap_px = 7.0;
  double missing_mark_px = 4.0;  ///< half size of the cross marking a bar without data
  double missing_mark_width_px = 1.6;
  /// Several charts in one picture (chart_grid): the band of its title above them (this
  /// project's choice, like the montage's title band).
  int grid_title_band_px = 44;
  double grid_title_font_px = 19.0;  ///< its title, a little larger than a chart's
};

/// A local occupancy grid (paper Fig. 5: "The colors red and green, respectively, represent
/// objects and free spaces. The color blue represents o_set trajectory, the initial positions of
/// each object in o_set, and the initial position of the agent").
struct LogStyle {
  double pixels_per_metre = 150.0;        ///< the LOG panel (3.1 m window: 465 px)
  double scene_pixels_per_metre = 100.0;  ///< the scene panel beside it
  Rgba red = Rgba::hex(0xE53935);
  Rgba green = Rgba::hex(0x43A047);
  Rgba blue = Rgba::hex(0x1E63E5);
  Rgba candidate = Rgba::hex(0xFFFFFF);  ///< a feasible subgoal candidate
  Rgba infeasible_candidate = Rgba::hex(0x9E9E9E);  ///< one whose pick-and-place failed
  Rgba candidate_outline = Rgba::hex(0x111111);
  double candidate_radius_px = 3.5;
  Rgba window_outline = Rgba::hex(0x111111);
  double window_outline_px = 2.0;
  int gap_px = 16;
  int margin_px = 12;
  int header_px = 52;  ///< title and area figures above the panels
  int min_width_px = 560;  ///< room for the header and the legend
  double font_px = 13.0;
};

/// The forest of o_set trees (paper Fig. 2) with node scores.
struct ForestStyle {
  double node_radius_px = 15.0;
  double level_spacing_px = 74.0;
  double sibling_spacing_px = 46.0;
  double tree_gap_px = 36.0;
  int margin_px = 20;
  int header_px = 64;  ///< title and colour scale
  int tree_label_px = 40;
  int min_width_px = 480;
  double score_scale_width_px = 160.0;  ///< the colour scale of S(n) in the header
  int score_scale_steps = 32;
  double font_px = 12.0;
  double score_font_px = 10.0;
  Rgba low_score = Rgba::hex(0xFFF5C0);
  Rgba high_score = Rgba::hex(0x127A6A);
  Rgba node_outline = Rgba::hex(0x333333);
  Rgba expanded_outline = Rgba::hex(0x000000);
  Rgba solution = Rgba::hex(0xD62020);
  Rgba edge = Rgba::hex(0x888888);
  double edge_width_px = 1.5;
  double solution_width_px = 3.0;
  double outline_px = 1.2;
  double expanded_outline_px = 2.6;
};

struct PlotParameters {
  RenderParameters render;
  TextStyle text;
  SceneStyle scene;
  MontageStyle montage;
  ChartStyle chart;
  LogStyle log;
  ForestStyle forest;
};

}  // namespace segman::plot
