// Pictures of a Phase II search trace (search_dump.hpp):
//  - the LOG picture (paper Fig. 5): beside the scene in the node's configuration with the LOG
//    window outlined and the node's relocation as a turquoise arrow, the window itself at a
//    larger scale: red = objects, green = free space, blue = the o_set path, the initial
//    positions of o_set and the agent's initial position; dots = the subgoal candidates the
//    LOG proposed (white: feasible, grey: the pick-and-place failed). Drawn from an expanded
//    node's "relocations" entry, the only LOGs whose polygons the trace records;
//  - the forest picture (paper Fig. 2): one tree per object subset, nodes coloured and labelled
//    by their score S(n), expanded nodes with a heavy rim, the solution node and its branch red,
//    each node labelled with the object whose relocation made it.
#pragma once

#include "plot/drawing.hpp"
#include "plot/fonts.hpp"
#include "plot/plot_parameters.hpp"
#include "plot/search_trace_reader.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace segman::plot {

/// Which LOG to draw. Defaults: the last node of the round (in file order) that has a LOG with
/// polygons, and that node's first such LOG (or its first one of `object`).
struct LogSelection {
  int search = 0;  ///< index into SearchDump::searches (the file's "rounds")
  std::optional<int> node_id;
  std::string object;
};

struct SelectedLog {
  const DumpSearch* search = nullptr;
  const DumpNode* node = nullptr;
  const DumpLog* log = nullptr;
};

/// The selection resolved in `dump`; an impossible one (no such round, node, object, or no LOG
/// with polygons at all) is an InputError(`file`, "--search-index" / "--node" / "--object" /
/// "rounds[i].nodes", ...).
SelectedLog select_log(const SearchDump& dump, const LogSelection& selection,
                       const std::string& file);

/// The LOG picture; `scene` (the dump's task) adds the scene panel, nullptr leaves it out.
Drawing log_picture(const SearchDump& dump, const SelectedLog& selected, const Scene* scene,
                    const PlotParameters& parameters, const Fonts& fonts);

/// Where the forest picture puts each node of a search (node centres in pixels, in the order of
/// DumpSearch::nodes): trees side by side in file order; in a tree, depth d at row
/// header + tree label + d * level_spacing, leaves at consecutive sibling_spacing slots in
/// depth-first order, a parent centred over its first and last child.
struct ForestLayout {
  std::vector<Vec2> node_centres;
  std::vector<double> tree_centres;  ///< x of each tree's label
  int width = 0, height = 0;
};
ForestLayout forest_layout(const DumpSearch& search, const ForestStyle& style, const Fonts& fonts);

/// The forest of round `search_index` (InputError(`file`, "--search-index", ...) if absent).
Drawing forest_picture(const SearchDump& dump, int search_index, const PlotParameters& parameters,
                       const Fonts& fonts, const std::string& file);

}  // namespace segman::plot
