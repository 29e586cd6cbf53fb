// SPDX-License-Identifier: MIT
#pragma once
// The one table of names of every enumeration a user can choose: the scenario reader parses them,
// aug_sim's --help lists them, error messages quote them and the metrics/trace files print them.
// Adding an enumerator is one line here.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "aug/control/pitch_controller.hpp"
#include "aug/control/super_twisting_algorithm.hpp"
#include "aug/scenario/scenario.hpp"
#include "aug/sim/closed_loop.hpp"
#include "aug/sim/cvode_options.hpp"

namespace aug::sim {

/// names<E>: the spellings of E's values, in the order --help lists them (first = default).
template <class E>
struct EnumNames;

template <class E, std::size_t N>
using NameList = std::array<std::pair<E, std::string_view>, N>;

template <>
struct EnumNames<Mode> {
  static constexpr NameList<Mode, 2> list{
      {{Mode::sampled, "sampled"}, {Mode::continuous, "continuous"}}};
};
template <>
struct EnumNames<Integrator> {
  static constexpr NameList<Integrator, 2> list{
      {{Integrator::rk4, "rk4"}, {Integrator::cvode, "cvode"}}};
};
template <>
struct EnumNames<ActuatorModel> {
  static constexpr NameList<ActuatorModel, 2> list{
      {{ActuatorModel::ideal, "ideal"}, {ActuatorModel::servo, "servo"}}};
};
template <>
struct EnumNames<Estimator> {
  static constexpr NameList<Estimator, 2> list{
      {{Estimator::none, "none"}, {Estimator::ekf, "ekf"}}};
};
template <>
struct EnumNames<Structure> {
  static constexpr NameList<Structure, 2> list{
      {{Structure::cascade, "cascade"}, {Structure::paper, "paper"}}};
};
template <>
struct EnumNames<DensityProfile> {
  static constexpr NameList<DensityProfile, 3> list{{{DensityProfile::constant, "constant"},
                                                     {DensityProfile::thermocline, "thermocline"},
                                                     {DensityProfile::table, "table"}}};
};
template <>
struct EnumNames<CvodeMethod> {
  static constexpr NameList<CvodeMethod, 2> list{
      {{CvodeMethod::bdf, "bdf"}, {CvodeMethod::adams, "adams"}}};
};
template <>
struct EnumNames<CvodeIteration> {
  static constexpr NameList<CvodeIteration, 2> list{
      {{CvodeIteration::newton, "newton"}, {CvodeIteration::fixed_point, "fixed_point"}}};
};
template <>
struct EnumNames<control::Algorithm> {  // each algorithm's Params::name, from the list
  static constexpr auto list = control::algorithm_names(control::AlgorithmList<double>{});
};
template <>
struct EnumNames<control::OuterLaw> {
  static constexpr NameList<control::OuterLaw, 4> list{
      {{control::OuterLaw::super_twisting, "super_twisting"},
       {control::OuterLaw::lqi, "lqi"},
       {control::OuterLaw::sliding, "sliding"},
       {control::OuterLaw::pilot, "pilot"}}};
};
template <>
struct EnumNames<control::Discretisation> {
  static constexpr NameList<control::Discretisation, 2> list{
      {{control::Discretisation::explicit_euler, "explicit"},
       {control::Discretisation::implicit, "implicit"}}};
};
template <>
struct EnumNames<control::BuoyancyLaw> {
  static constexpr NameList<control::BuoyancyLaw, 2> list{
      {{control::BuoyancyLaw::super_twisting, "super_twisting"},
       {control::BuoyancyLaw::volume, "volume"}}};
};
template <>
struct EnumNames<control::InputGain> {
  static constexpr NameList<control::InputGain, 2> list{
      {{control::InputGain::unnormalised, "unnormalised"},
       {control::InputGain::normalised, "normalised"}}};
};

/// The spelling of `value` ("?" for a value outside the table).
template <class E>
constexpr std::string_view name_of(E value) noexcept {
  for (const auto& entry : EnumNames<E>::list)
    if (entry.first == value) return entry.second;
  return "?";
}

/// The value spelled `text`, or nothing.
template <class E>
constexpr std::optional<E> parse_name(std::string_view text) noexcept {
  for (const auto& entry : EnumNames<E>::list)
    if (entry.second == text) return entry.first;
  return std::nullopt;
}

/// "a, b, c" (for error messages) or, with separator "|", "a|b|c" (for usage lines).
template <class E>
std::string name_list(std::string_view separator = ", ") {
  std::string out;
  for (const auto& entry : EnumNames<E>::list) {
    if (!out.empty()) out += separator;
    out += entry.second;
  }
  return out;
}

}  // namespace aug::sim
