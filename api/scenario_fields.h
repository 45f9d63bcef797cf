// The scenario document, declared once: the tables of scenario_fields*.cc give every field its
// JSON key, type, unit, default (the seed paper's values, solver/scenario.h), range and doc.
#pragma once

#include "api/field_spec.h"

namespace slopesph::api {

const spec::ObjectSpec& scenario_spec();  // the whole document

// Its parts, declared in scenario_fields_model.cc, scenario_fields_materials.cc,
// scenario_fields_base.cc and scenario_fields_run.cc.
const spec::VariantSpec& geometry_spec();
const spec::ObjectSpec& material_spec();  // scenario_fields_materials.cc, with the two below
spec::Field materials_field();
spec::Field material_zones_field();
spec::Field water_table_field();  // scenario_fields_water.cc
const spec::ObjectSpec& discretization_spec();
const spec::VariantSpec& base_spec();  // scenario_fields_base.cc, with motion_at_field()
spec::Field motion_at_field();        // ground_motion.motion_at, in the sine and record forms
const spec::ObjectSpec& gravity_loading_spec();
const spec::VariantSpec& ground_motion_spec();
const spec::ObjectSpec& damping_spec();
const spec::ObjectSpec& artificial_viscosity_spec();
const spec::ObjectSpec& artificial_stress_spec();
const spec::ObjectSpec& time_integration_spec();
const spec::ObjectSpec& output_spec();
const spec::ObjectSpec& strength_reduction_spec();

}  // namespace slopesph::api
