#include "ui/export_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "export/output_names.h"
#include "export/record_paths.h"
#include "io/image_format.h"
#include "render/still_render.h"
#include "ui/export_layout.h"
#include "ui/item_record.h"

namespace ps::ui {

namespace layout = export_layout;
namespace fs = std::filesystem;

std::string describeFormat(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "PNG: lossless, keeps alpha";
    case ImageFormat::Jpeg: return "JPEG: lossy, no alpha";
    case ImageFormat::Exr: return "OpenEXR: linear floats, keeps alpha";
    case ImageFormat::Tiff: return "TIFF: lossless, keeps alpha";
    case ImageFormat::Hdr: return "Radiance HDR: linear floats, no alpha, no scene record";
  }
  return "";
}

PixelSize exportSize(const ExportSettings& settings, PixelSize viewport) {
  switch (settings.size) {
    case SizeChoice::Viewport: return viewport;
    case SizeChoice::TwiceViewport: return {viewport.width * 2, viewport.height * 2};
    case SizeChoice::Custom: return settings.custom;
  }
  return viewport;
}

std::string clampSettings(ExportSettings& settings) {
  std::string note;
  auto clampSide = [&note](int& side, const char* name) {
    const int clamped = std::clamp(side, 1, render::kMaxStillSize);
    if (clamped == side) return;
    note += std::string(note.empty() ? "" : "; ") + name + " " + std::to_string(side) + " is outside 1.." +
            std::to_string(render::kMaxStillSize) + ", using " + std::to_string(clamped);
    side = clamped;
  };
  clampSide(settings.custom.width, "width");
  clampSide(settings.custom.height, "height");
  if (settings.supersample != 1 && settings.supersample != 2 && settings.supersample != 4) settings.supersample = 1;
  settings.jpegQuality = std::clamp(settings.jpegQuality, 1, 100);
  return note;
}

bool wantsTransparency(const ExportSettings& settings, ImageFormat format) {
  return settings.transparent && io::keepsAlpha(format) && settings.source == SourceChoice::Scene;
}

OutputSpec outputSpecFor(const ExportSettings& settings, ImageFormat format, PixelSize size, int samples) {
  OutputSpec out;
  out.width = size.width;
  out.height = size.height;
  out.samples = samples;
  out.supersample = settings.supersample;
  out.transparent = wantsTransparency(settings, format);
  out.format = format;
  out.jpegQuality = settings.jpegQuality;
  out.record = settings.record;
  switch (format) {
    case ImageFormat::Png: out.bits = settings.pngBits; break;
    case ImageFormat::Exr: out.bits = settings.exrFloat ? 32 : 16; break;
    case ImageFormat::Tiff: out.bits = settings.tiffBits; break;
    case ImageFormat::Jpeg:
    case ImageFormat::Hdr: break;
  }
  return out;
}

int sequenceFrames(const ExportSettings& settings) {
  const double frames = std::round(settings.duration * settings.fps);
  return std::isfinite(frames) ? int(std::clamp(frames, 1.0, 1.0e6)) : 1;
}

namespace {

// export_layout.h's grid is in pixels at ImGui's built-in 13-pixel font; it
// grows with the font actually drawn (a TTF, the UI scale), so that labels
// and choices keep their room.
float em(float pixels) { return pixels * ImGui::GetFontSize() / 13.0f; }

const ImVec4 kErrorColour(1.0f, 0.45f, 0.45f, 1.0f);

// Every row is one frame high, so rows sit on the grid of export_layout.h.
void rowLabel(const char* text) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(text);
}

template <class T>
void radioAt(int slot, const char* label, T& value, T choice) {
  ImGui::SameLine(em(layout::kLabelColumn + float(slot) * layout::kSlotWidth));
  if (item::RadioButton(label, value == choice)) value = choice;
}

void drawFormatRows(ExportSettings& s, const Result<ImageFormat>& format) {
  rowLabel("Format");
  ImGui::SameLine(em(layout::kLabelColumn));
  if (!format) {
    ImGui::TextColored(kErrorColour, "%s", format.error().c_str());
    rowLabel("Options");
    ImGui::SameLine(em(layout::kLabelColumn));
    ImGui::TextDisabled("none until the format is known");
    return;
  }
  ImGui::TextUnformatted(describeFormat(*format).c_str());
  switch (*format) {
    case ImageFormat::Png:
      rowLabel("Depth");
      radioAt(0, "8-bit", s.pngBits, 8);
      radioAt(1, "16-bit", s.pngBits, 16);
      break;
    case ImageFormat::Jpeg:
      rowLabel("Quality");
      ImGui::SameLine(em(layout::kLabelColumn));
      ImGui::SetNextItemWidth(2.0f * em(layout::kSlotWidth));
      item::SliderInt("##quality", &s.jpegQuality, 1, 100, "%d", ImGuiSliderFlags_AlwaysClamp);
      break;
    case ImageFormat::Exr:
      rowLabel("Channels");
      radioAt(0, "half", s.exrFloat, false);
      radioAt(1, "float", s.exrFloat, true);
      break;
    case ImageFormat::Tiff:
      rowLabel("Depth");
      radioAt(0, "8-bit", s.tiffBits, 8);
      radioAt(1, "16-bit", s.tiffBits, 16);
      radioAt(2, "32-bit float", s.tiffBits, 32);
      break;
    case ImageFormat::Hdr:
      rowLabel("Options");
      ImGui::SameLine(em(layout::kLabelColumn));
      ImGui::TextDisabled("32-bit float, nothing to choose");
      break;
  }
}

void drawSizeRows(ExportSettings& s, const ExportPanelView& view) {
  const bool withUi = s.source == SourceChoice::WindowWithUi;
  ImGui::BeginDisabled(withUi);
  rowLabel("Size");
  radioAt(0, "Viewport", s.size, SizeChoice::Viewport);
  radioAt(1, "2x viewport", s.size, SizeChoice::TwiceViewport);
  radioAt(2, "Custom", s.size, SizeChoice::Custom);
  ImGui::EndDisabled();

  rowLabel("Pixels");
  const bool editable = s.size == SizeChoice::Custom && !withUi;
  // Show the size that will be written; only Custom edits the stored one.
  PixelSize shown = withUi ? view.window : exportSize(s, view.viewport);
  PixelSize& edited = editable ? s.custom : shown;
  ImGui::BeginDisabled(!editable);
  ImGui::SameLine(em(layout::kLabelColumn));
  ImGui::SetNextItemWidth(em(layout::kSlotWidth - 24.0f));
  item::InputInt("##width", &edited.width, 0, 0);
  ImGui::SameLine();
  ImGui::TextUnformatted("x");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(em(layout::kSlotWidth - 24.0f));
  item::InputInt("##height", &edited.height, 0, 0);
  ImGui::EndDisabled();

  ImGui::BeginDisabled(withUi);
  rowLabel("Supersample");
  radioAt(0, "1x", s.supersample, 1);
  radioAt(1, "2x", s.supersample, 2);
  radioAt(2, "4x", s.supersample, 4);
  ImGui::EndDisabled();
}

bool keepsAlpha(const Result<ImageFormat>& format) { return format && io::keepsAlpha(*format); }

void drawSourceRow(ExportSettings& s, const Result<ImageFormat>& format) {
  rowLabel("Picture");
  radioAt(0, "Scene only", s.source, SourceChoice::Scene);
  radioAt(1, "With UI", s.source, SourceChoice::WindowWithUi);
  ImGui::SameLine(em(layout::kLabelColumn + 2.0f * em(layout::kSlotWidth)));
  ImGui::BeginDisabled(!keepsAlpha(format) || s.source == SourceChoice::WindowWithUi);
  item::Checkbox("Transparent", &s.transparent);
  ImGui::EndDisabled();
}

// What the picture tells whoever it is shared with (export/record_paths.h);
// the hover says it in full.
void drawRecordRow(ExportSettings& s) {
  rowLabel("Record");
  radioAt(0, "Relative", s.record, RecordLevel::Relative);
  radioAt(1, "Full paths", s.record, RecordLevel::Full);
  radioAt(2, "None", s.record, RecordLevel::None);
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", exporting::recordLevelNote(s.record).c_str());
}

void outcomeLine(const ExportOutcome& outcome) {
  if (outcome.text.empty()) return;
  if (outcome.failed) ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
  ImGui::TextWrapped("%s", outcome.text.c_str());
  if (outcome.failed) ImGui::PopStyleColor();
}

// Why something the user chose does not apply, below the Export row so
// that the rows above never move.
void drawNotes(const ExportPanelState& state, const Result<ImageFormat>& format, const ExportPanelView& view) {
  const ExportSettings& s = state.settings;
  if (!state.clampNote.empty()) ImGui::TextWrapped("%s", state.clampNote.c_str());
  if (!format) ImGui::TextWrapped("Export needs a name whose extension names an image format.");
  if (s.source == SourceChoice::WindowWithUi)
    ImGui::TextWrapped("With UI reads the window back at its size, %dx%d: the size, supersampling and "
                       "transparency above do not apply.",
                       view.window.width, view.window.height);
  else if (s.transparent && format && !io::keepsAlpha(*format))
    ImGui::TextWrapped("Only PNG, EXR and TIFF keep a transparent background; this file will be opaque.");
  if (s.record != RecordLevel::Relative) ImGui::TextWrapped("%s", exporting::recordLevelNote(s.record).c_str());
}

// A progress bar with Cancel beside it, and the rate below; true on Cancel.
bool drawSequenceProgress(const exporting::SequenceProgress& p) {
  const float fraction = p.total > 0 ? float(p.written) / float(p.total) : 0.0f;
  const std::string overlay = std::to_string(p.written) + "/" + std::to_string(p.total) + " frames";
  ImGui::ProgressBar(fraction, ImVec2(-em(70.0f), 0.0f), overlay.c_str());
  ImGui::SameLine();
  const bool cancel = item::Button("Cancel", ImVec2(-1.0f, 0.0f));
  ImGui::Text("%.1f frames/s, about %.0f s left", p.framesPerSecond(), p.remaining().count());
  return cancel;
}

// Start, duration and rate on one row, as "Start [0] s, for [2] s at [30] fps".
void drawSequenceTimes(ExportSettings& s) {
  auto number = [](const char* id, double& value, double lo, double hi, float width, const char* after) {
    ImGui::SetNextItemWidth(width);
    item::InputDouble(id, &value, 0.0, 0.0, "%.3g");
    if (!std::isfinite(value)) value = lo;
    value = std::clamp(value, lo, hi);
    ImGui::SameLine();
    ImGui::TextUnformatted(after);
  };
  rowLabel("Start");
  ImGui::SameLine(em(layout::kLabelColumn));
  number("##start", s.startTime, -1.0e6, 1.0e6, em(64.0f), "s, for");
  ImGui::SameLine();
  number("##duration", s.duration, 0.001, 3600.0, em(64.0f), "s at");
  ImGui::SameLine();
  number("##fps", s.fps, 1.0, 240.0, em(48.0f), "fps");
}

ExportAction drawSequence(ExportPanelState& state, const ExportPanelView& view) {
  ExportSettings& s = state.settings;
  drawSequenceTimes(s);
  rowLabel("Pattern");
  ImGui::SameLine(em(layout::kLabelColumn));
  ImGui::SetNextItemWidth(-1.0f);
  item::InputText("##pattern", &s.pattern);

  const auto pattern = exporting::FramePattern::parse(s.pattern);
  const auto format = io::formatForPath(s.pattern);
  const int frames = sequenceFrames(s);
  if (!pattern)
    ImGui::TextColored(kErrorColour, "%s", pattern.error().c_str());
  else if (!format)
    ImGui::TextColored(kErrorColour, "%s", format.error().c_str());
  else
    ImGui::TextDisabled("%d frames, %.3g s to %.3g s; %s", frames, s.startTime,
                        s.startTime + double(frames - 1) / s.fps, describeFormat(*format).c_str());

  ExportAction action = ExportAction::None;
  if (view.running) {
    if (drawSequenceProgress(*view.running)) action = ExportAction::CancelSequence;
    return action;
  }
  ImGui::BeginDisabled(!pattern || !format);
  if (item::Button("Export sequence")) action = ExportAction::StartSequence;
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Each frame is the scene alone (With UI is for stills), at the size, supersampling,\n"
                      "background and format options above. A missing folder is made.");
  ImGui::SameLine();
  ImGui::TextDisabled("scene only, options above");
  outcomeLine(state.sequence);
  return action;
}

}  // namespace

ExportAction drawExportControls(ExportPanelState& state, const ExportPanelView& view) {
  ExportSettings& s = state.settings;
  rowLabel("File");
  ImGui::SameLine(em(layout::kLabelColumn));
  ImGui::SetNextItemWidth(-1.0f);
  item::InputText("##file", &s.file);
  const auto format = io::formatForPath(s.file);
  drawFormatRows(s, format);
  drawSizeRows(s, view);
  drawSourceRow(s, format);
  drawRecordRow(s);
  if (const std::string note = clampSettings(s); !note.empty()) state.clampNote = note;

  ExportAction action = ExportAction::None;
  ImGui::BeginDisabled(!format || view.running.has_value());
  if (item::Button("Export", ImVec2(em(layout::kExportButtonWidth), 0.0f))) action = ExportAction::Still;
  ImGui::EndDisabled();
  ImGui::SameLine(em(layout::kLabelColumn));
  item::Checkbox("Overwrite an existing file", &s.overwrite);
  outcomeLine(state.still);
  drawNotes(state, format, view);

  ImGui::Separator();
  if (item::CollapsingHeader("Sequence")) {
    const ExportAction sequence = drawSequence(state, view);
    if (sequence != ExportAction::None) action = sequence;
  }
  return action;
}

}  // namespace ps::ui
