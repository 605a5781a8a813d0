// The field table of ValidatorTolerances (parameter_table/parameter_table.hpp): the benchmark's
// rules, recorded in every run folder's manifest, never set per planner.
#include "manipulation_plan/validator.hpp"

#include "parameter_table/parameter_table.hpp"

namespace segman {

void visit_parameters(ValidatorTolerances& p, ParameterVisitor& v) {
  using S = ParameterSource;
  const ParameterRange pos = greater_than(0.0);
  v.field("interpolation_step", p.interpolation_step, {"m", S::Project, pos, "largest spacing of the checked points along a motion"});
  v.field("between_samples", p.between_samples, {"m", S::Project, pos, "refinement between checked points stops at stretches this short"});
  v.field("penetration", p.penetration, {"m", S::Project, at_least(0.0), "largest accepted penetration (Box2D float geometry, optimizer residuals)"});
  v.field("touch", p.touch, {"m", S::Project, at_least(0.0), "agent-object distance at the start of a transfer, at most"});
  v.field("continuity", p.continuity, {"m", S::Project, at_least(0.0), "largest gap between consecutive segments"});
  v.field("offset", p.offset, {"m", S::Project, at_least(0.0), "a transfer's offset must match the object's position to this"});
  v.field("goal", p.goal, {"m", S::Paper, at_least(0.0), "every goal object's centre ends this close to its goal"});
  v.field("stability_max_motion", p.stability_max_motion, {"m", S::Project, at_least(0.0), "at a release one physics step may move no body further"});
}

}  // namespace segman
