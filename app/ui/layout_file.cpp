#include "ui/layout_file.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <iostream>
#include <system_error>

#include "ui/config_files.h"
#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::ui {

namespace {

using nlohmann::json;

constexpr int kVersion = 1;

// Five decimals: a hundredth of a pixel at 2000 pixels, well inside the
// half pixel a share keeps for rounding (ui::dragSplitter), and 0.58 is
// written as 0.58.
json written(float share) { return std::round(double(share) * 1e5) / 1e5; }

Result<float> share(const json& splits, const char* name) {
  const auto it = splits.find(name);
  if (it == splits.end() || !it->is_number()) return fail(std::string("the split \"") + name + "\" is missing");
  const float v = it->get<float>();
  if (!(v > 0.0f && v < 1.0f)) return fail(std::string("the split \"") + name + "\" is not between 0 and 1");
  return v;
}

Status readSplits(const json& splits, PanelLayout& out) {
  if (!splits.is_object()) return fail("it has no \"splits\"");
  for (auto [name, field] : {std::pair{"columns", &out.columns}, std::pair{"left", &out.left}, std::pair{"right", &out.right}}) {
    auto v = share(splits, name);
    if (!v) return fail(v.error());
    *field = *v;
  }
  if (const auto it = splits.find("rightTop"); it != splits.end() && !it->is_null()) {
    auto v = share(splits, "rightTop");
    if (!v) return fail(v.error());
    out.rightTop = *v;
  }
  return {};
}

Status readAreas(const json& areas, PanelLayout& out) {
  if (!areas.is_object()) return fail("it has no \"areas\"");
  std::array<bool, kPanelCount> seen{};
  for (const auto& [name, area] : areas.items()) {
    const auto at = areaNamed(name);
    if (!at) return fail("it names an area \"" + name + "\" the IDE does not have");
    AreaPanels& target = out.areas[std::size_t(*at)];
    if (!area.is_object() || !area.contains("panels") || !area["panels"].is_array())
      return fail("the area \"" + name + "\" lists no panels");
    for (const json& p : area["panels"]) {
      const auto panel = p.is_string() ? panelNamed(p.get<std::string>()) : std::nullopt;
      if (!panel) return fail("the area \"" + name + "\" holds " + p.dump() + ", which is no panel of the IDE");
      if (seen[std::size_t(*panel)]) return fail(p.dump() + " is in two places");
      seen[std::size_t(*panel)] = true;
      target.panels.push_back(*panel);
    }
    const json selected = area.value("selected", json(0));
    const bool fits = selected.is_number_integer() && selected.get<long long>() >= 0 &&
                      (target.panels.empty() || selected.get<std::size_t>() < target.panels.size());
    if (!fits) return fail("the area \"" + name + "\" selects no tab it has");
    target.selected = target.panels.empty() ? 0 : selected.get<std::size_t>();
  }
  for (std::size_t i = 0; i < kPanelCount; ++i)
    if (!seen[i]) return fail(std::string("it has no place for the ") + panelName(Panel(i)) + " panel");
  return {};
}

}  // namespace

std::string layoutJson(const PanelLayout& l) {
  json areas = json::object();
  for (std::size_t i = 0; i < kAreaCount; ++i) {
    json panels = json::array();
    for (Panel p : l.areas[i].panels) panels.push_back(panelName(p));
    areas[areaName(Area(i))] = {{"panels", panels}, {"selected", l.areas[i].selected}};
  }
  const json rightTop = l.rightTop ? written(*l.rightTop) : json(nullptr);
  const json splits = {
      {"columns", written(l.columns)}, {"left", written(l.left)}, {"rightTop", rightTop}, {"right", written(l.right)}};
  return json{{"version", kVersion}, {"splits", splits}, {"areas", areas}}.dump(2) + "\n";
}

Result<PanelLayout> parseLayout(std::string_view text) {
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return fail("it is not JSON");
  if (!doc.is_object() || doc.value("version", json()) != json(kVersion))
    return fail("it is not a layout of this version of the IDE (version " + std::to_string(kVersion) + ")");
  PanelLayout out;
  if (auto ok = readSplits(doc.value("splits", json()), out); !ok) return fail(ok.error());
  if (auto ok = readAreas(doc.value("areas", json()), out); !ok) return fail(ok.error());
  return out;
}

std::optional<std::filesystem::path> userLayoutFile(bool userSettings) {
  if (!userSettings) return std::nullopt;
  auto file = configFile("layout.json");
  if (!file) {
    std::cerr << "ProgrammableShading: " << file.error() << "\n";
    return std::nullopt;
  }
  return *file;
}

LoadedLayout loadLayout(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {defaultPanelLayout(), {}};
  auto text = live::readTextFile(file);
  auto parsed = text ? parseLayout(*text) : Result<PanelLayout>(fail(text.error()));
  if (parsed) return {std::move(*parsed), {}};
  // The layout is saved on every change and at exit, which would write the
  // default over the file: it goes aside first, so a hand edit gone wrong is
  // there to mend.
  std::filesystem::path aside = file;
  aside += ".damaged";
  std::filesystem::rename(file, aside, ec);
  const std::string kept = ec ? " (it could not be kept aside: " + ec.message() + ")" : "; it is kept as " + aside.string();
  return {defaultPanelLayout(), "the saved panel layout " + file.string() + " was not used (" + parsed.error() +
                                    "): the default layout is shown" + kept};
}

Status saveLayout(const std::filesystem::path& file, const PanelLayout& layout) {
  if (auto ok = live::writeFileAtomically(file, layoutJson(layout)); !ok)
    return fail("the panel layout was not saved: " + ok.error());
  return {};
}

}  // namespace ps::ui
