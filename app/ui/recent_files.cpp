#include "ui/recent_files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <system_error>

#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::ui {

namespace fs = std::filesystem;

RecentFiles RecentFiles::fromJson(const std::string& text, std::string* message) {
  RecentFiles out;
  const auto json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object() || !json.contains("recent") || !json["recent"].is_array()) {
    if (message) *message = "is not a list of recent files ({\"recent\": [...]}), so the list starts empty";
    return out;
  }
  for (const auto& item : json["recent"]) {
    if (!item.is_string() || item.get<std::string>().empty()) continue;
    if (out.files_.size() == kMax) break;
    const fs::path p = item.get<std::string>();
    if (std::find(out.files_.begin(), out.files_.end(), p) == out.files_.end()) out.files_.push_back(p);
  }
  return out;
}

std::string RecentFiles::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : files_) list.push_back(f.string());
  return nlohmann::json{{"recent", list}}.dump(2) + "\n";
}

RecentFiles RecentFiles::load(const fs::path& file, std::string* message) {
  if (message) message->clear();
  std::error_code ec;
  if (!fs::exists(file, ec)) return {};
  auto text = live::readTextFile(file);
  if (!text) {
    if (message) *message = "cannot read " + file.string() + ": " + text.error();
    return {};
  }
  std::string why;
  RecentFiles out = fromJson(*text, &why);
  if (!why.empty() && message) *message = file.string() + " " + why;
  return out;
}

Status RecentFiles::save(const fs::path& file) const { return live::writeFileAtomically(file, toJson()); }

void RecentFiles::add(const fs::path& file) {
  std::error_code ec;
  fs::path absolute = fs::absolute(file, ec);
  if (ec) absolute = file;
  absolute = absolute.lexically_normal();
  remove(absolute);
  files_.insert(files_.begin(), absolute);
  if (files_.size() > kMax) files_.resize(kMax);
}

void RecentFiles::remove(const fs::path& file) { files_.erase(std::remove(files_.begin(), files_.end(), file), files_.end()); }

}  // namespace ps::ui
