// Every constant of SeGMan's Phase II, the guided forward search for obstacle removal (paper
// section IV-B, docs/design.md), in one place.
//
// Defaults are the values of the public reference implementation (*ref*, the Python code that
// produced Table I); where the paper names a constant the reference does not have (alpha, gamma of
// eq. 2) the default is the reference's closest analogue and the comment says so.
#pragma once

#include <stdexcept>
#include <string>

namespace segman {

class ParameterVisitor;

/// How the pairwise DTW distances between path segments are mapped to [0, 1] before linking
/// (paper IV-B.2: "normalised"; the paper does not say how).
enum class DistanceNormalisation {
  /// *ref* (weight_collision_pairs): (d - m) / (M - m) with m the smallest non-zero and M the
  /// largest entry of the matrix; left unnormalised when M <= m (e.g. only two subsets, whose
  /// single distance then is compared to the threshold in metres).
  MinMaxNonZero,
  /// d / M: divide by the largest entry.
  MaxEntry,
};

/// Which node score the forest search ranks nodes by (paper IV-B.4).
enum class NodeScoreVariant {
  /// *ref* node_score: (S_x * sqrt(w_o) * m)^2 + c0 * sqrt(1 / V_n), m = 1 + number of the other
  /// objects of o_set reachable. This produced Table I.
  Reference,
  /// Paper eq. 2: alpha * sqrt(1/V_n) + gamma^V_n * (|C_i| / max_k |C_k|) * ((1/|o_set|) S_r S_x)^2.
  Paper,
};

/// How the surviving obstacle subsets are grouped into clusters (paper IV-B.2).
enum class SubsetClustering {
  Dtw,     ///< the paper's: DTW distances of the removal-path segments, linked below a threshold
  Random,  ///< ablation: clusters of the same sizes as DTW's, their members drawn at random
};

/// What the configuration score S_x of a node is (paper IV-B.3).
enum class LogScoring {
  Occupancy,  ///< the paper's: green and blue areas of the local occupancy grids
  Uniform,    ///< ablation: 1 for every node (the LOG does not rank nodes)
};

struct Phase2Parameters {
  // ---- IV-B.1 forward search (consumed by the search loop) ----
  /// y: surviving subsets per batch of preliminary elimination (*ref* find_collision_pairs N=2).
  int subsets_per_batch = 2;
  /// Node expansions before Phase II gives up (*ref* remove_obstacle max_iter = 50).
  int max_expansions = 50;
  /// ... for a stuck carry Phase I handed over while it could still go on alone (its own outer
  /// iterations, new object paths). This project's choice: over the generated suite at seed 1,
  /// carry-side rounds that cleared took 1, 2, 5, 13 and 36 expansions; one that failed took
  /// 50 (21 s), and grid-032 spent 54 s in a failed one before Phase I solved it alone in 0.1 s.
  int stuck_carry_expansions = 20;
  /// A type-1 blockage handed over with stuck places (Blockage::avoid) is also cleared by making
  /// room there: a movable obstacle closer to a stuck place than this many agent diameters
  /// crowds it (the agent cannot pass between the two to get round the goal object), and once
  /// every such obstacle is moved away, an object path through the stuck places counts
  /// (PathClearance::RoomAtStuckPlaces). Where the stuck place is the only way on (the exit of
  /// the one doorway), no route avoids it and only the room can clear it. This project's
  /// choice: one diameter, the agent's own width.
  double stuck_room_diameters = 1.0;
  /// Test every new child for termination as soon as it is made (the paper: the search ends
  /// "when a node is found" with the path), rather than only once it wins a selection, as *ref*
  /// does. Off (*ref*): a clearing child may wait expansions behind its parent's re-selections,
  /// but the eager tests cost a pick plan per child on type 0 and change the random draws after
  /// them, which made Four Blocks slower on the whole (measured: docs/CHANGELOG.md).
  bool check_new_children = false;
  /// Children kept per expanded object, best scores first (*ref* generate_subnode sample_count=3).
  int children_kept = 3;
  /// Weight of the soft positionDiff objective of a relocation (*ref* scale 1e1, ry.OT.sos).
  double relocation_position_weight = 1e1;
  /// Trees are added y at a time: the next batch of subsets joins the forest once every tree of
  /// the forest has expanded a node at depth >= this - 1 (the paper's "after the existing y trees
  /// reach a certain depth threshold"; it gives no value) or has no open node left. 1 = as soon
  /// as each tree's root was expanded, which is when *ref* adds its next batch (select_node
  /// returns isFirst once every included pair has been tried).
  int tree_depth_threshold = 1;
  /// Subgoal candidates tried per relocated object and expansion (paper IV-B.5: "a randomly
  /// sampled subset of these subgoals is tested"). *ref* tries every proposed candidate
  /// (reference_candidate_count: ~100 on an open window), one KOMO solve each; this
  /// implementation draws this many uniformly from the green region instead: each try is a
  /// full pick-and-place, and children_kept = 3 of them survive anyway.
  int relocation_candidates = 6;
  /// Side of the square window, around the object's current position, of the LOG whose green
  /// region proposes its subgoal candidates (metres; 0 = log_window_side(), *ref*'s camera).
  /// A smaller window proposes shorter relocations: in the confined tasks (Four Blocks, Lock) the
  /// useful moves are shifts of a few decimetres, which the uniform draw over 3.1 m rarely
  /// proposes, and a short carry is a far easier pick-and-place than a long one. *ref* passes a
  /// radius of 0.8 m to generate_subnode (unused there); the default is that radius.
  double candidate_window_side = 1.6;
  /// Green points drawn per candidate tried: the candidates tried are the first
  /// relocation_candidates of them at which the object's own footprint fits (collides with no
  /// wall or body). The green region is free for a point, not for the object's footprint: near
  /// a wall most of it is out of reach for a 1 m bar, and a subgoal the footprint cannot occupy
  /// only tests how the optimizer fails. Points that fit are a uniform sample of the green
  /// region restricted to fitting positions; if too few fit, the rest are taken unfiltered.
  int candidate_oversampling = 8;
  /// Pick-and-place steps per phase of a relocation (*ref* generate_subnode slicesPerPhase=20).
  int relocation_slices = 20;
  /// A relocation that moves the object less than this (metres) leaves the configuration as it
  /// was and is not a new node: with a soft positionDiff the optimizer may give up on the
  /// subgoal and leave the object in place. A quarter of the agent's diameter.
  double min_relocation = 0.1;
  /// Extra attempts of a failed relocation (KomoParameters::pick_and_place_retries for these
  /// problems). *ref* solves each candidate once; the next candidate is the retry.
  int relocation_retries = 0;
  /// Grasps tried when asking whether the agent can reach an object of o_set (S_r) and, for
  /// type 0, whether a node's configuration has a pick plan for the goal object (*ref*
  /// is_reachable / remove_obstacle call find_pick_path with K=3).
  int reach_grasp_trials = 3;
  /// Bi-RRT restarts of each of those pick paths (*ref* N=1).
  int reach_rrt_tries = 1;
  /// Bi-RRT restarts of a preliminary-elimination query (*ref* find_collision_pairs N=1).
  int elimination_rrt_tries = 1;
  /// Bi-RRT restarts of the type-1 termination check, the object path in a node's configuration
  /// (*ref* remove_obstacle run_rrt N=3).
  int termination_rrt_tries = 3;
  /// Phase II runs (rounds) one SeGMan planning call may start: Phase I hands over at every
  /// blockage, and Lock or Slot are blocked more than once. *ref* bounds them by its 20 outer
  /// iterations; this bound is separate so a run that keeps getting blocked ends sooner.
  int max_removal_rounds = 8;

  // ---- IV-B.2 object set generation: path-segment clustering ----
  /// Half side of the square around each obstacle centre whose bounding box delimits the path
  /// segment compared by DTW (*ref* find_collision_pairs: size = 0.5 m).
  double segment_region_half_size = 0.5;
  /// Subsets whose normalised DTW distance is below this are linked (*ref*: 0.25).
  double cluster_link_threshold = 0.25;
  /// Normalisation of the DTW matrix (*ref*: min-max over non-zero entries).
  DistanceNormalisation distance_normalisation = DistanceNormalisation::MinMaxNonZero;
  /// A subset's weight S_o is multiplied by this each time one of its nodes is selected again
  /// (*ref* select_node weight_discount = 0.8).
  double reselection_discount = 0.8;
  /// Clustering of the survivors (ablation switch: random, of the same cluster sizes).
  SubsetClustering subset_clustering = SubsetClustering::Dtw;

  // ---- IV-B.3 local occupancy grid (LOG) ----
  /// The reference renders a LOG with a top-down camera: 30 x 30 px, 3.1 m above the floor,
  /// focal length 1 (rai: in units of the image height). A pixel at depth d spans
  /// d / (f * pixels) metres, so the window side is d / f = 3.1 m and a cell is 3.1/30 = 0.103 m,
  /// 0.0107 m^2. Here the window is a square of that side, intersected with the floor (outside
  /// the floor the reference camera sees background, which is neither green nor blue).
  int log_camera_pixels = 30;
  /// The node's configuration score S_x (ablation switch: uniform).
  LogScoring log_scoring = LogScoring::Occupancy;
  double log_camera_height = 3.1;       ///< metres above the floor (*ref* camera frames)
  double log_camera_focal_length = 1.0; ///< rai focalLength, relative to the image height
  /// Score of one green (free) cell of the reference image (*ref* scene_score: +0.0022 per pixel).
  double green_score_per_cell = 0.0022;
  /// Area of that cell (*ref*: "w = 0.0022 per 0.0107 m^2 cell"; (3.1/30)^2 = 0.010678).
  double log_cell_area = 0.0107;
  /// Blue cells count this many times a green one (paper IV-B.3 "weighted twice as much";
  /// *ref* 0.0044 per blue pixel).
  double blue_weight_factor = 2.0;
  /// Radius of the blue disc at the start of the removal path (*ref*: the first path clone is an
  /// ssCylinder of radius 0.3; the others have radius 0.2, the agent radius).
  double start_disc_radius = 0.3;
  /// Discs are regular polygons with this many vertices (one vertex on the +x axis). Areas are
  /// exact for that polygon: N/2 r^2 sin(2 pi / N) = 0.994 pi r^2 for N = 32, i.e. below 1e-3 m^2
  /// for the agent's disc, a tenth of a reference cell.
  int disc_segments = 32;
  /// Rounded box corners (rai ssBox radius r) are approximated with this many segments per
  /// quarter circle; 0 = use the bounding rectangle. Default 0: the rounded corners of the
  /// scenes (r = 0.02) change a footprint by (4 - pi) r^2 = 3.4e-4 m^2, 3% of one reference cell,
  /// while 4 extra vertices per corner make every Boolean operation slower.
  int corner_segments_per_quarter = 0;
  /// Subgoal candidates: the reference shuffles the green pixels and keeps every 6th, so it
  /// proposes (green area / cell area) / 6 candidates (see reference_candidate_count).
  int candidate_keep_every = 6;
  /// Rejection sampling of green points gives up after this many draws per requested candidate
  /// (only reached when green is below ~0.1% of the window).
  int candidate_attempts_per_sample = 1000;

  // ---- IV-B.4 node selection ----
  /// Which score select_best ranks by (default: the reference's, which produced Table I).
  NodeScoreVariant node_score_variant = NodeScoreVariant::Reference;
  /// c0 of the reference's exploration term c0 * sqrt(1 / V_n) (*ref* node_score c0 = 0.3).
  double reference_exploration = 0.3;
  /// alpha of eq. 2 (the paper gives no value; default: the reference's c0).
  double paper_alpha = 0.3;
  /// gamma of eq. 2 (the paper gives no value; default: the reference's per-selection discount
  /// 0.8, which plays the same role on the exploitation term).
  double paper_gamma = 0.8;
  /// The terms of the node score, each switchable for the ablation study (docs/experiments.md):
  /// the subset weight w_o (paper: the cluster ratio and 1/|o_set|), the reachability multiplier
  /// m (paper: S_r) and the exploration term c0 sqrt(1/V_n) (paper: alpha sqrt(1/V_n)).
  bool score_subset_weight = true;
  bool score_reachability = true;
  bool score_exploration = true;

  /// Side of the square LOG window in metres (3.1 m with the reference camera).
  double log_window_side() const { return log_camera_height / log_camera_focal_length; }
  /// Side of the candidate window (candidate_window_side, or the LOG window's for 0).
  double candidate_log_window_side() const {
    return candidate_window_side > 0.0 ? candidate_window_side : log_window_side();
  }
  /// Score per square metre of green: w = 0.0022 / 0.0107 m^-2.
  double green_score_per_m2() const { return green_score_per_cell / log_cell_area; }

  /// Throws std::invalid_argument naming the first nonsensical value (the field table's ranges,
  /// phase2_parameters.cpp, say the same for `--set`).
  void validate() const {
    auto require = [](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(std::string("Phase2Parameters: ") + what);
    };
    require(subsets_per_batch >= 1, "subsets_per_batch must be >= 1");
    require(max_expansions >= 0, "max_expansions must be >= 0");
    require(stuck_carry_expansions >= 0, "stuck_carry_expansions must be >= 0");
    require(stuck_room_diameters >= 0.0, "stuck_room_diameters must be >= 0");
    require(children_kept >= 1, "children_kept must be >= 1");
    require(tree_depth_threshold >= 1, "tree_depth_threshold must be >= 1");
    require(relocation_candidates >= 1, "relocation_candidates must be >= 1");
    require(candidate_window_side >= 0.0, "candidate_window_side must be >= 0");
    require(candidate_oversampling >= 1, "candidate_oversampling must be >= 1");
    require(relocation_slices >= 2, "relocation_slices must be >= 2");
    require(min_relocation >= 0.0, "min_relocation must be >= 0");
    require(relocation_retries >= 0, "relocation_retries must be >= 0");
    require(reach_grasp_trials >= 1 && reach_rrt_tries >= 1 && elimination_rrt_tries >= 1 &&
                termination_rrt_tries >= 1,
            "grasp trials and Bi-RRT tries must be >= 1");
    require(max_removal_rounds >= 0, "max_removal_rounds must be >= 0");
    require(segment_region_half_size >= 0.0, "segment_region_half_size must be >= 0");
    require(reselection_discount > 0.0 && reselection_discount <= 1.0,
            "reselection_discount must be in (0, 1]");
    require(log_camera_pixels >= 1, "log_camera_pixels must be >= 1");
    require(log_camera_height > 0.0 && log_camera_focal_length > 0.0,
            "log camera height and focal length must be > 0");
    require(log_cell_area > 0.0, "log_cell_area must be > 0");
    require(start_disc_radius >= 0.0, "start_disc_radius must be >= 0");
    require(disc_segments >= 3, "disc_segments must be >= 3");
    require(corner_segments_per_quarter >= 0, "corner_segments_per_quarter must be >= 0");
    require(candidate_keep_every >= 1, "candidate_keep_every must be >= 1");
    require(candidate_attempts_per_sample >= 1, "candidate_attempts_per_sample must be >= 1");
    require(paper_gamma > 0.0, "paper_gamma must be > 0");
  }
};

/// The field table (parameter_table/parameter_table.hpp).
void visit_parameters(Phase2Parameters& p, ParameterVisitor& v);

}  // namespace segman
