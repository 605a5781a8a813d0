#include "planner/phase2/object_set_selection.hpp"

namespace segman {

ObjectSetSelection::ObjectSetSelection(const BlockedPathQuery& query, std::vector<int> obstacles,
                                       Configuration initial, const Phase2Parameters& params)
    : query_(query),
      generator_(std::move(obstacles)),
      initial_(std::move(initial)),
      params_(params) {}

EliminationBatch ObjectSetSelection::next_batch(std::mt19937_64& rng, const Deadline& deadline) {
  EliminationBatch batch;
  batch.batch = batches_++;
  while (batch.survivors < params_.subsets_per_batch) {
    if (deadline.expired()) {
      batch.stopped = true;
      break;
    }
    const std::optional<ObjectSet> subset = generator_.next();
    if (!subset) break;
    const PathResult path = query_.path_with_removed(initial_.agent, *subset, rng, deadline);
    batch.tried.push_back(*subset);
    batch.survived.push_back(path.found);
    batch.path_points.push_back(path.found ? static_cast<int>(path.waypoints.size()) : 0);
    if (!path.found) continue;
    survivors_.push_back({*subset, path.waypoints, batch.batch});
    ++batch.survivors;
  }
  if (batch.survivors > 0) cluster(rng);
  return batch;
}

void ObjectSetSelection::cluster(std::mt19937_64& rng) {
  // The segment region: the bounding box of the squares around every survivor's objects, at
  // their positions when Phase II started (*ref* find_collision_pairs).
  std::vector<Vec2> centres;
  std::vector<ObjectSet> subsets;
  for (const SurvivingSubset& s : survivors_) {
    subsets.push_back(s.subset);
    for (int body : s.subset) centres.push_back(initial_.bodies[body]);
  }
  const SegmentRegion region = SegmentRegion::around(centres, params_.segment_region_half_size);
  segments_.clear();
  for (const SurvivingSubset& s : survivors_)
    segments_.push_back(segment_inside(s.removal_path, region));
  distances_ = dtw_distance_matrix(segments_);
  normalised_ = normalise_distances(distances_, params_.distance_normalisation);
  clusters_ = link_subsets(subsets, normalised_, params_.cluster_link_threshold);
  if (params_.subset_clustering == SubsetClustering::Random)
    clusters_ = shuffle_cluster_members(clusters_, subsets, rng);

  // New weights; the discounts already applied carry over (see the file comment).
  std::vector<int> selections(survivors_.size(), 0);
  if (scores_)
    for (int i = 0; i < scores_->size(); ++i) selections[i] = scores_->selections(i);
  scores_.emplace(subsets, clusters_, params_.reselection_discount);
  for (std::size_t i = 0; i < selections.size(); ++i)
    for (int k = 0; k < selections[i]; ++k) scores_->discount(static_cast<int>(i));
}

}  // namespace segman
