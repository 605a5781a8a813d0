// The field table of WorldParameters (parameter_table/parameter_table.hpp).
#include "world/world_parameters.hpp"

#include "parameter_table/parameter_table.hpp"

namespace segman {

void visit_parameters(WorldParameters& p, ParameterVisitor& v) {
  using S = ParameterSource;
  v.field("min_core_half_extent", p.min_core_half_extent, {"m", S::Project, greater_than(0.0), "thinner core rectangles are widened to it (Box2D clipping needs a face)"});
  v.field("core_contact_gap", p.core_contact_gap, {"m", S::Project, at_least(0.0), "below this gap between cores the contact manifold gives the distance, not GJK"});
  v.field("initial_overlap_tolerance", p.initial_overlap_tolerance, {"m", S::Project, at_least(0.0), "deepest overlap a scene's initial state may have"});
  v.field("stability_time_step", p.stability_time_step, {"s", S::Project, greater_than(0.0), "stability test: Box2D's customary 60 Hz step"});
  v.field("stability_velocity_iterations", p.stability_velocity_iterations, {"count", S::Project, at_least(1), "stability test: velocity iterations (Box2D manual)"});
  v.field("stability_position_iterations", p.stability_position_iterations, {"count", S::Project, at_least(1), "stability test: position iterations (Box2D manual)"});
  v.field("stability_length_scale", p.stability_length_scale, {"1", S::Project, greater_than(0.0), "stability test: the dynamic copy is this much larger (b2_linearSlop is 5 mm)"});
}

}  // namespace segman
