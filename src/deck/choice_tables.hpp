#pragma once
// Every choice field of the card registry that selects a model enum maps to it
// through one declared table here (text -> value). The builders read a choice
// only through `choose(card, table)`; the test ChoiceTables.MatchTheRegistry
// checks that every table lists exactly the registry's choices of its field, so
// a choice added to a card without a value in its table fails at test time, and
// a value left out of a switch does not compile (-Wswitch on the enums).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "deck/deck_checker.hpp"
#include "model/analysis_case.hpp"
#include "model/forward_flight.hpp"
#include "model/rotor_model.hpp"
#include "model/structural_options.hpp"

namespace imra::deck {

template <typename E>
struct ChoiceTable {
  std::string_view card, field;
  std::vector<std::pair<std::string_view, E>> entries;
};

// The value of a checked card's choice field. The checker has already rejected
// any text outside the registry's choices (a located deck error), so a text
// missing from the table is a bug in the tables: std::logic_error naming it.
template <typename E>
E choose(const Card& c, const ChoiceTable<E>& t) {
  const std::string& text = c.text(t.field);
  for (const auto& [name, value] : t.entries)
    if (name == text) return value;
  throw std::logic_error("choice table " + std::string(t.card) + " " + std::string(t.field) + " has no entry for '" +
                         text + "'");
}

inline const ChoiceTable<model::RootType>& root_type_choices() {
  static const ChoiceTable<model::RootType> t{
      "ROOT", "TYPE", {{"CLAMPED", model::RootType::Hingeless}, {"ARTICUL", model::RootType::Articulated}}};
  return t;
}
inline const ChoiceTable<model::TunedStiffness>& tuned_stiffness_choices() {
  static const ChoiceTable<model::TunedStiffness> t{"TUNE",
                                                    "PARAM",
                                                    {{"EIFLAP", model::TunedStiffness::EiFlap},
                                                     {"EILAG", model::TunedStiffness::EiLag},
                                                     {"GJ", model::TunedStiffness::Gj}}};
  return t;
}
inline const ChoiceTable<model::StructuralPath>& path_choices() {
  static const ChoiceTable<model::StructuralPath> t{"STRUCT",
                                                    "PATH",
                                                    {{"EXPLICIT", model::StructuralPath::Explicit},
                                                     {"SEMIIMP", model::StructuralPath::SemiImplicit},
                                                     {"IMPLICIT", model::StructuralPath::FullyImplicit}}};
  return t;
}
inline const ChoiceTable<model::JacobianMethod>& jacobian_choices() {
  static const ChoiceTable<model::JacobianMethod> t{"STRUCT",
                                                    "JACOBIAN",
                                                    {{"AD", model::JacobianMethod::Automatic},
                                                     {"FD", model::JacobianMethod::FiniteDifference},
                                                     {"ANALYTIC", model::JacobianMethod::Analytic}}};
  return t;
}
inline const ChoiceTable<bool>& tension_axial_choices() {
  static const ChoiceTable<bool> t{"STRUCT", "TENSION", {{"CENTRIF", false}, {"AXIAL", true}}};
  return t;
}
inline const ChoiceTable<model::SectionChoice::Shape>& section_shape_choices() {
  using S = model::SectionChoice::Shape;
  static const ChoiceTable<S> t{"SECTION", "SHAPE", {{"RECT", S::Rectangle}, {"ELLIPSE", S::Ellipse}, {"BOX", S::Box}}};
  return t;
}
inline const ChoiceTable<bool>& section_composite_choices() {
  static const ChoiceTable<bool> t{"SECTION", "LAYUP", {{"ISO", false}, {"COMP", true}}};
  return t;
}
inline const ChoiceTable<bool>& section_warping_choices() {
  static const ChoiceTable<bool> t{"SECTION", "WARPING", {{"NONE", false}, {"BILINEAR", true}}};
  return t;
}
inline const ChoiceTable<bool>& section_shear_table_choices() {
  static const ChoiceTable<bool> t{"SECTION", "SHEAR", {{"LINEAR", false}, {"TABLE", true}}};
  return t;
}
inline const ChoiceTable<model::TrimKind>& trim_kind_choices() {
  static const ChoiceTable<model::TrimKind> t{"TRIM",
                                              "KIND",
                                              {{"PROPUL", model::TrimKind::Propulsive},
                                               {"WINDTUN", model::TrimKind::WindTunnel},
                                               {"PRESCR", model::TrimKind::Prescribed}}};
  return t;
}
inline const ChoiceTable<model::WindTunnelTarget>& trim_target_choices() {
  static const ChoiceTable<model::WindTunnelTarget> t{
      "TRIM", "TARGET", {{"FLAP", model::WindTunnelTarget::Flapping}, {"MOMENT", model::WindTunnelTarget::HubMoments}}};
  return t;
}
inline const ChoiceTable<model::InflowModel>& inflow_choices() {
  static const ChoiceTable<model::InflowModel> t{"TRIM",
                                                 "INFLOW",
                                                 {{"UNIFORM", model::InflowModel::Uniform},
                                                  {"DREES", model::InflowModel::Drees},
                                                  {"NONE", model::InflowModel::None},
                                                  {"GIVEN", model::InflowModel::Given}}};
  return t;
}
inline const ChoiceTable<model::ResponseMethod>& response_method_choices() {
  static const ChoiceTable<model::ResponseMethod> t{"PERIOD",
                                                    "METHOD",
                                                    {{"QL", model::ResponseMethod::Quasilinearization},
                                                     {"HB", model::ResponseMethod::HarmonicBalance},
                                                     {"TIME", model::ResponseMethod::TimeIntegration}}};
  return t;
}
inline const ChoiceTable<model::SweepParameter>& sweep_parameter_choices() {
  static const ChoiceTable<model::SweepParameter> t{"SWEEP",
                                                    "PARAM",
                                                    {{"MU", model::SweepParameter::AdvanceRatio},
                                                     {"CT", model::SweepParameter::Weight},
                                                     {"PLY", model::SweepParameter::PlyAngle},
                                                     {"PATH", model::SweepParameter::Path},
                                                     {"RHO", model::SweepParameter::Density}}};
  return t;
}
inline const ChoiceTable<model::StabilityRoute>& stability_route_choices() {
  static const ChoiceTable<model::StabilityRoute> t{
      "FLOQUET", "ROUTE", {{"AUTO", model::StabilityRoute::Automatic}, {"FLOQUET", model::StabilityRoute::Floquet}}};
  return t;
}

inline const ChoiceTable<model::DynamicInflowModel>& dynamic_inflow_choices() {
  static const ChoiceTable<model::DynamicInflowModel> t{
      "DYNINF", "MODEL", {{"NONE", model::DynamicInflowModel::None},
                 {"PITT", model::DynamicInflowModel::PittPeters},
                 {"PETERS", model::DynamicInflowModel::PetersHe}}};
  return t;
}
inline const ChoiceTable<model::InflowClosure>& inflow_closure_choices() {
  static const ChoiceTable<model::InflowClosure> t{"DYNINF",
                                                   "CLOSURE",
                                                   {{"CYCLIC", model::InflowClosure::Cyclic},
                                                    {"COLLECT", model::InflowClosure::Collective},
                                                    {"COINC", model::InflowClosure::Coincident},
                                                    {"DIFFER", model::InflowClosure::Differential}}};
  return t;
}

// SUBCASE: the same choices as STRUCT PATH, SECTION WARPING and SHEAR (a blank field keeps the deck's).
inline const ChoiceTable<model::StructuralPath>& subcase_path_choices() {
  static const ChoiceTable<model::StructuralPath> t{"SUBCASE", "PATH", path_choices().entries};
  return t;
}
inline const ChoiceTable<bool>& subcase_warping_choices() {
  static const ChoiceTable<bool> t{"SUBCASE", "WARPING", section_warping_choices().entries};
  return t;
}
inline const ChoiceTable<bool>& subcase_shear_table_choices() {
  static const ChoiceTable<bool> t{"SUBCASE", "SHEAR", section_shear_table_choices().entries};
  return t;
}

// Card, field and the texts of every table (for the test against the registry).
struct ChoiceTableTexts {
  std::string_view card, field;
  std::vector<std::string_view> texts;
};
template <typename E>
ChoiceTableTexts texts_of(const ChoiceTable<E>& t) {
  ChoiceTableTexts out{t.card, t.field, {}};
  for (const auto& e : t.entries) out.texts.push_back(e.first);
  return out;
}
inline std::vector<ChoiceTableTexts> all_choice_tables() {
  return {texts_of(root_type_choices()),       texts_of(tuned_stiffness_choices()),
          texts_of(path_choices()),            texts_of(jacobian_choices()),
          texts_of(tension_axial_choices()),   texts_of(section_shape_choices()),
          texts_of(section_composite_choices()), texts_of(section_warping_choices()),
          texts_of(section_shear_table_choices()), texts_of(trim_kind_choices()),
          texts_of(trim_target_choices()),     texts_of(inflow_choices()),
          texts_of(response_method_choices()), texts_of(sweep_parameter_choices()),
          texts_of(stability_route_choices()), texts_of(subcase_path_choices()),
          texts_of(subcase_warping_choices()), texts_of(subcase_shear_table_choices()),
          texts_of(dynamic_inflow_choices()),  texts_of(inflow_closure_choices())};
}

}  // namespace imra::deck
