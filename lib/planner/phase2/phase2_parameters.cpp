// The field table of Phase2Parameters (parameter_table/parameter_table.hpp).
#include "planner/phase2/phase2_parameters.hpp"

#include "parameter_table/parameter_table.hpp"

namespace segman {

void visit_parameters(Phase2Parameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  const ParameterRange nonneg = at_least(0.0), pos = greater_than(0.0);
  // IV-B.1 forward search
  v.field("subsets_per_batch", p.subsets_per_batch, {"count", S::Reference, at_least(1), "y: surviving subsets per batch of preliminary elimination"});
  v.field("max_expansions", p.max_expansions, {"count", S::Reference, at_least(0), "node expansions before Phase II gives up"});
  v.field("stuck_carry_expansions", p.stuck_carry_expansions, {"count", S::Project, at_least(0), "... for a stuck carry Phase I could still go on from alone"});
  v.field("stuck_room_diameters", p.stuck_room_diameters, {"agent diameters", S::Project, nonneg, "an obstacle this close to a stuck place crowds it (room to make there)"});
  v.field("check_new_children", p.check_new_children, {"bool", S::Paper, any_value(), "test every new child for termination at once (reference: only when selected)"});
  v.field("children_kept", p.children_kept, {"count", S::Reference, at_least(1), "children kept per expanded object, best scores first"});
  v.field("relocation_position_weight", p.relocation_position_weight, {"1/m^2", S::Reference, pos, "weight of the soft positionDiff of a relocation"});
  v.field("tree_depth_threshold", p.tree_depth_threshold, {"depth", S::Reference, at_least(1), "the next batch of subsets joins once every tree reached this depth"});
  v.field("relocation_candidates", p.relocation_candidates, {"count", S::Project, at_least(1), "subgoal candidates tried per relocated object and expansion"});
  v.field("candidate_window_side", p.candidate_window_side, {"m", S::Reference, nonneg, "side of the LOG window proposing candidates (0: the LOG camera's)"});
  v.field("candidate_oversampling", p.candidate_oversampling, {"count", S::Project, at_least(1), "green points drawn per candidate, the first that fit are tried"});
  v.field("relocation_slices", p.relocation_slices, {"count", S::Reference, at_least(2), "pick-and-place steps per phase of a relocation"});
  v.field("min_relocation", p.min_relocation, {"m", S::Project, nonneg, "a relocation moving the object less is no new node"});
  v.field("relocation_retries", p.relocation_retries, {"count", S::Reference, at_least(0), "extra attempts of a failed relocation"});
  v.field("reach_grasp_trials", p.reach_grasp_trials, {"count", S::Reference, at_least(1), "grasps tried to decide whether the agent reaches an object"});
  v.field("reach_rrt_tries", p.reach_rrt_tries, {"count", S::Reference, at_least(1), "Bi-RRT restarts of each of those pick paths"});
  v.field("elimination_rrt_tries", p.elimination_rrt_tries, {"count", S::Reference, at_least(1), "Bi-RRT restarts of a preliminary-elimination query"});
  v.field("termination_rrt_tries", p.termination_rrt_tries, {"count", S::Reference, at_least(1), "Bi-RRT restarts of the type-1 termination check"});
  v.field("max_removal_rounds", p.max_removal_rounds, {"count", S::Project, at_least(0), "Phase II runs one planning call may start"});
  // IV-B.2 object set generation
  v.field("segment_region_half_size", p.segment_region_half_size, {"m", S::Reference, nonneg, "half side of the squares around obstacles delimiting the DTW segments"});
  v.field("cluster_link_threshold", p.cluster_link_threshold, {"1", S::Reference, nonneg, "subsets closer than this (normalised DTW) are linked"});
  choice_field(v, "distance_normalisation", p.distance_normalisation, {{"min_max_non_zero", DistanceNormalisation::MinMaxNonZero}, {"max_entry", DistanceNormalisation::MaxEntry}}, {"", S::Reference, any_value(), "how the DTW matrix is mapped to [0, 1]"});
  v.field("reselection_discount", p.reselection_discount, {"1", S::Reference, ParameterRange{0.0, 1.0, true, false}, "S_o is multiplied by this each time its tree is selected again"});
  choice_field(v, "subset_clustering", p.subset_clustering, {{"dtw", SubsetClustering::Dtw}, {"random", SubsetClustering::Random}}, {"", S::Paper, any_value(), "clusters by DTW of the removal paths, or (ablation) random clusters of the same sizes"});
  // IV-B.3 LOG
  choice_field(v, "log_scoring", p.log_scoring, {{"occupancy", LogScoring::Occupancy}, {"uniform", LogScoring::Uniform}}, {"", S::Paper, any_value(), "S_x from the local occupancy grids, or (ablation) 1 for every node"});
  v.field("log_camera_pixels", p.log_camera_pixels, {"px", S::Reference, at_least(1), "LOG resolution: the reference's 30 x 30 camera"});
  v.field("log_camera_height", p.log_camera_height, {"m", S::Reference, pos, "LOG camera height (window side = height / focal length)"});
  v.field("log_camera_focal_length", p.log_camera_focal_length, {"1", S::Reference, pos, "LOG camera focal length, relative to the image height"});
  v.field("green_score_per_cell", p.green_score_per_cell, {"1", S::Reference, nonneg, "score of one green (free) cell"});
  v.field("log_cell_area", p.log_cell_area, {"m^2", S::Reference, pos, "area of that cell ((3.1/30)^2)"});
  v.field("blue_weight_factor", p.blue_weight_factor, {"1", S::Paper, nonneg, "blue cells count this many times a green one"});
  v.field("start_disc_radius", p.start_disc_radius, {"m", S::Reference, nonneg, "radius of the blue disc at the start of the removal path"});
  v.field("disc_segments", p.disc_segments, {"count", S::Project, at_least(3), "vertices of the polygons approximating discs"});
  v.field("corner_segments_per_quarter", p.corner_segments_per_quarter, {"count", S::Project, at_least(0), "segments per rounded box corner (0: bounding rectangle)"});
  v.field("candidate_keep_every", p.candidate_keep_every, {"count", S::Reference, at_least(1), "the reference keeps every 6th green pixel as a candidate"});
  v.field("candidate_attempts_per_sample", p.candidate_attempts_per_sample, {"count", S::Project, at_least(1), "rejection-sampling draws per requested candidate"});
  // IV-B.4 node selection
  choice_field(v, "node_score_variant", p.node_score_variant, {{"reference", NodeScoreVariant::Reference}, {"paper", NodeScoreVariant::Paper}}, {"", S::Reference, any_value(), "the reference's node score (Table I) or the paper's eq. 2"});
  v.field("reference_exploration", p.reference_exploration, {"1", S::Reference, nonneg, "c0 of the exploration term c0 sqrt(1/V_n)"});
  v.field("paper_alpha", p.paper_alpha, {"1", S::Project, nonneg, "alpha of eq. 2 (no value in the paper: the reference's c0)"});
  v.field("paper_gamma", p.paper_gamma, {"1", S::Project, pos, "gamma of eq. 2 (no value in the paper: the reference's discount)"});
  v.field("score_subset_weight", p.score_subset_weight, {"bool", S::Paper, any_value(), "node score uses the subset weight w_o (ablation: off = 1)"});
  v.field("score_reachability", p.score_reachability, {"bool", S::Paper, any_value(), "node score uses the reachability multiplier (ablation: off = 1)"});
  v.field("score_exploration", p.score_exploration, {"bool", S::Paper, any_value(), "node score has the exploration term (ablation: off = 0)"});
}

}  // namespace segman
