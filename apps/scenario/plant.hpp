// SPDX-License-Identifier: MIT
#pragma once
// [plant], [model] (GliderParameters, kGliderParameterFields) and [[events]] (parameter changes).

#include <string>

#include "../toml_section.hpp"
#include "aug/scenario/scenario.hpp"

namespace aug::apps::scenario {

/// [plant] or [model]: every GliderParameters field under its name (kGliderParameterFields); an
/// absent key keeps its value in `p` (Graver's default for [plant], the plant's for [model]).
inline void read_parameters(Section& s, GliderParameters<double>& p) {
  for (const auto& f : kGliderParameterFields<double>)
    f.of(p) = s.number(f.name, f.of(p));
  const Status st = p.validate();
  if (!st) s.fail(st.error().field, to_message(st.error()));  // the fields' names are the keys
  s.done();
}

/// The table's names as text ("m_h, m_p, ...").
inline std::string parameter_names() {
  std::string names;
  for (const auto& f : kGliderParameterFields<double>)
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

/// [[events]] entry `e`: at t the plant's hydrodynamics become hydro_factor x those at t = 0, or
/// its parameter `parameter` becomes `value`. `before` (the plant just before this event) becomes
/// the plant after it, which must be valid; `previous_t`: the event before's time.
inline sim::ParameterEvent read_event(Section& e, const GliderParameters<double>& plant,
                                      GliderParameters<double>& before, double previous_t) {
  sim::ParameterEvent ev;
  ev.t = e.number("t", 0, true);
  if (ev.t < 0) e.fail("t", "must be >= 0");
  // Applied in list order: an earlier time listed later would wait for the one before it.
  if (ev.t < previous_t)
    e.fail("t", "must not precede the previous event (t = " + Section::shortest(previous_t) + ")");
  const bool factor = e.has("hydro_factor"), one = e.has("parameter") || e.has("value");
  if (factor && one)
    e.fail(e.has("parameter") ? "parameter" : "value",
           "give either hydro_factor or parameter and value, not both");
  if (!factor && !one)
    e.fail("hydro_factor", "missing (give hydro_factor, or parameter and value)");
  const char* key = "hydro_factor";
  if (factor) {
    ev.hydro_factor = e.positive("hydro_factor", 1, true);
  } else {
    if (!e.has("parameter")) e.fail("parameter", "missing (the name of the parameter value sets)");
    const std::string name = e.text("parameter", "");
    ev.parameter = glider_parameter_index(name);
    if (!ev.sets_parameter())
      e.fail("parameter", "'" + name + "' is not one of: " + parameter_names());
    ev.value = e.number("value", 0, true);
    key = "value";
  }
  e.done();
  before = ev.applied(before, plant);
  const Status st = before.validate();
  if (!st) e.fail(key, "the plant it makes is invalid: " + to_message(st.error()));
  return ev;
}

/// [[events]]: the plant's changes in time, each checked on the plant the ones before leave.
inline void read_events(Section& top, const GliderParameters<double>& plant,
                        std::vector<sim::ParameterEvent>& events, const std::string& file) {
  const toml::array* list = top.array_of_tables("events");
  if (!list) return;
  int i = 0;
  GliderParameters<double> plant_now = plant;  // the plant as the events leave it
  for (const auto& node : *list) {
    Section e(*node.as_table(), "events[" + std::to_string(i++) + "]", file);
    events.push_back(read_event(e, plant, plant_now, events.empty() ? 0.0 : events.back().t));
  }
}

}  // namespace aug::apps::scenario
