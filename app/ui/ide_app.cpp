#include "ui/ide_app.h"

#include <algorithm>
#include <cassert>
#include <cstdio>

#include <imgui.h>

#include <iostream>

#include "base/mesh_kind.h"
#include "ui/item_record.h"
#include "watch/text_file.h"
#include "render/scene_renderer.h"
#include "render/warm_up.h"
#include "render/window_frame.h"
#include "ui/editor_panel.h"
#include "ui/imgui_compat.h"
#include "ui/layout_file.h"
#include "ui/log_panel.h"
#include "ui/log_rows.h"
#include "ui/main_menu.h"
#include "ui/menu_dispatch.h"
#include "ui/shaders_panel.h"
#include "ui/status_bar.h"
#include "ui/uniforms_panel.h"
#include "ui/viewport_panel.h"

namespace ps::ui {

namespace {

std::vector<std::unique_ptr<live::LiveReloader>> reloadersFor(const std::vector<live::SceneSession*>& sessions,
                                                              const std::vector<live::FileWatcher*>& watchers) {
  assert(!sessions.empty() && sessions.size() == watchers.size());
  std::vector<std::unique_ptr<live::LiveReloader>> out;
  for (std::size_t i = 0; i < sessions.size(); ++i)
    out.push_back(std::make_unique<live::LiveReloader>(*sessions[i], *watchers[i]));
  return out;
}

}  // namespace

IdeApp::IdeApp(IdeHost host, live::SceneSession& scene, live::FileWatcher& watcher, int samples, FrameOptions frames)
    : IdeApp(std::move(host), Drawn{nullptr, {&scene}, {&watcher}}, samples, std::move(frames)) {}

namespace {

std::vector<live::SceneSession*> sessionsOf(live::SceneObjects& objects) {
  std::vector<live::SceneSession*> out;
  for (auto& object : objects.objects()) out.push_back(&object->session);
  return out;
}

}  // namespace

IdeApp::IdeApp(IdeHost host, live::SceneObjects& objects, const std::vector<live::FileWatcher*>& watchers,
               int samples, FrameOptions frames)
    : IdeApp(std::move(host), Drawn{&objects, sessionsOf(objects), watchers}, samples, std::move(frames)) {}

IdeApp::IdeApp(IdeHost host, Drawn drawn, int samples, FrameOptions frames)
    : window_(host.window),
      objects_(drawn.objects),
      sessions_(std::move(drawn.sessions)),
      reloaders_(reloadersFor(sessions_, drawn.watchers)),
      ws_(*sessions_.front(), *reloaders_.front(), drawn.watchers.front()->modeDescription()),
      imgui_(std::move(host.imgui), host.userSettings),
      itemMap_(ItemMap::fromEnvironment()),
      panels_(userLayoutFile(host.userSettings)),
      samples_(samples),
      sceneView_(frames.redraw),
      watchdogMs_(frames.watchdogMs),
      frameLog_(std::move(frames.log)),
      files_(host.userSettings) {
  ws_.mesh = frames.mesh;
  time_.setPlaying(frames.timePlaying);
  ws_.viewport = initialViewportQuality(frames.viewportQuality, window_.info().renderer, samples);
  // Said once, on the terminal; the Status bar says it while it lasts. A
  // dialog at every start on a software renderer would be a nag.
  if (frames.viewportQuality == cli::ViewportQualityChoice::Auto && ws_.viewport.fast)
    std::cerr << "ProgrammableShading: " << window_.info().renderer << " draws in software: the Viewport is "
              << describeViewportQuality(true, samples) << "; View > Viewport quality has the full one, and "
              << "exports and screenshots are " << describeViewportQuality(false, samples) << "\n";
  ws_.meshMessages = first().meshWarnings();
  // Start with the fragment shader open: that is what people edit first.
  ws_.open(first().shaders().sources().fragment);
  window_.setInputHandler(this);
  ws_.wake = [&window = window_] { window.postEmptyEvent(); };
  examples_ = exampleScenes();
  // No upload before the first frame: the window and its panels come
  // first, and the first scene frame takes what is decoded by then (see
  // placePanels()).
  for (live::SceneSession* s : sessions_) s->holdTextureUploadsAbove(0);
  if (objects_ != nullptr) {
    const scene::SceneCamera& c = objects_->scene().camera;
    camera_ = render::OrbitCamera(scene::cameraPose(c));
    const Lens lens = scene::lensOf(c);
    camera_.fovY = lens.fovY;
    camera_.nearPlane = lens.nearPlane;
    camera_.farPlane = lens.farPlane;
    selectObject(0);
    // An edit of the scene file in another editor opens it again.
    reloaders_.front()->watchExtra(objects_->scene().path);
  }
  if (frames.buildThread) startBuildWorker();
}

void IdeApp::startBuildWorker() {
  // The worker's compile reaches the window through the driver's shader
  // cache (shader/build_worker.h); with the cache off (driverLogs is null
  // then) it would only do the work twice.
  if (first().shaders().sources().driverLogs == nullptr) return;
  auto context = window_.createSharedContext();
  if (!context) {
    std::cerr << "ProgrammableShading: " << context.error() << "; shaders are built on the window's thread\n";
    return;
  }
  auto worker = live::BuildWorker::start(std::move(*context), [&window = window_] { window.postEmptyEvent(); },
                                         live::BuildWorker::cacheWriteGraceFor(window_.info().renderer));
  if (!worker) {
    std::cerr << "ProgrammableShading: " << worker.error() << "; shaders are built on the window's thread\n";
    return;
  }
  buildWorker_ = std::move(*worker);
  for (std::size_t i = 0; i < reloaders_.size(); ++i)
    reloaders_[i]->buildEditsOn(buildWorker_.get(), [this, i] { return warmUpFor(i); });
}

live::BuildWorker::WarmUp IdeApp::warmUpFor(std::size_t i) const {
  const live::MeshKind mesh = objects_ != nullptr ? objects_->objects()[i]->mesh : ws_.mesh;
  const live::SceneSession& s = *sessions_[i];
  const render::WarmUpState state =
      render::warmUpStateOf(s.mesh(mesh), s.textures(), ws_.viewport.floatColour() ? render::TargetColour::Float16
                                                                                    : render::TargetColour::Unorm8,
                            ws_.viewport.samples());
  return render::warmUpWith(state);
}

IdeApp::~IdeApp() { window_.setInputHandler(nullptr); }

void IdeApp::addWarning(std::string text) { ws_.warnings.push_back(std::move(text)); }

Status IdeApp::edit(const std::filesystem::path& file, int line, int column) {
  std::string why;
  if (ws_.open(file, &why) == nullptr) return fail(why);
  // The cursor and the keyboard go there once the panels have their places
  // (run): a focus asked for before the first frame goes to no window.
  startPlaces_.push_back({file, std::max(line, 1), column});
  return {};
}

bool IdeApp::overViewport(double x, double y) const {
  return x >= viewport_.minX && x < viewport_.maxX && y >= viewport_.minY && y < viewport_.maxY &&
         viewport_.hovered && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
}

// A press and its release can land in one frame. ImGui's input queue then
// applies the press in that frame and the release in the next (where a
// button acts), and what changed (a tab switched, a message) shows in the
// one after: so every input event asks for three frames, and input the
// queue still holds after those keeps frames coming (run).
//
// The handout's keys and drags over the viewport skip that queue: they are
// replayed from the window's events after layout. ImGui 1.92 no longer
// loses a tap shorter than a frame, but its queue hands a frame one press
// or release per key, so at a few frames per second a burst of arrow keys
// would turn the camera one step per frame, long after the keys; and a frame
// sees only the pointer's last position, where the events keep each step of
// a drag. Replayed, every event acts in the frame after it arrived, in order.
namespace {
constexpr int kFramesAfterInput = 3;
}  // namespace

void IdeApp::onKey(platform::Key key, bool pressed, bool /*repeat*/) {
  input_.push_back({InputEvent::Kind::Key, key, {}, pressed, 0.0, 0.0});
  framesPending_ = std::max(framesPending_, kFramesAfterInput);
}

void IdeApp::onMouseButton(platform::MouseButton button, bool pressed, double x, double y) {
  input_.push_back({InputEvent::Kind::Button, {}, button, pressed, x, y});
  framesPending_ = std::max(framesPending_, kFramesAfterInput);
}

void IdeApp::onCursor(double x, double y) {
  input_.push_back({InputEvent::Kind::Cursor, {}, {}, false, x, y});
  framesPending_ = std::max(framesPending_, kFramesAfterInput);
}

void IdeApp::replayInput() {
  const ImGuiIO& io = ImGui::GetIO();
  // ImGui documents WantCaptureKeyboard as the flag to read before handing
  // keys to the application: a text field or a held widget has them.
  const bool keysFree = !(io.WantCaptureKeyboard || io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper);
  for (const InputEvent& e : input_) {
    switch (e.kind) {
      case InputEvent::Kind::Key:
        if (keysFree && (viewport_.focused || overViewport(io.MousePos.x, io.MousePos.y)))
          apply(controls_.key(e.key, e.pressed));
        break;
      case InputEvent::Kind::Button:
        // A press starts a drag only on the picture; a release always ends one.
        if (!e.pressed || overViewport(e.x, e.y)) apply(controls_.mouseButton(e.button, e.pressed, e.x, e.y));
        break;
      case InputEvent::Kind::Cursor: apply(controls_.cursor(e.x, e.y)); break;
    }
    feedShaderMouse(e);
  }
  input_.clear();
}

void IdeApp::feedShaderMouse(const InputEvent& e) {
  const bool over = overViewport(e.x, e.y);
  if (e.kind == InputEvent::Kind::Button && e.button == platform::MouseButton::Left) {
    if (e.pressed && over) shaderMouse_.press(targetPixel(viewport_, e.x, e.y));
    if (!e.pressed) shaderMouse_.release();
  }
  if (e.kind == InputEvent::Kind::Cursor && over) shaderMouse_.move(targetPixel(viewport_, e.x, e.y));
}

void IdeApp::onFramebufferResize(int, int) { framesPending_ = std::max(framesPending_, 2); }

void IdeApp::onDrop(const std::vector<std::string>& paths, double x, double y) {
  files_.queueDrop({paths.begin(), paths.end()}, float(x), float(y));
  framesPending_ = std::max(framesPending_, kFramesAfterInput);
}

void IdeApp::onContentScale(float x, float y) {
  imgui_.setContentScale(std::max(x, y));
  framesPending_ = std::max(framesPending_, kFramesAfterInput);
}

int IdeApp::run() {
  // Two frames before any input is read: ImGui finds what is under the
  // pointer from the frame before, so a click queued earlier would miss its
  // button in the first.
  for (int i = 0; i < 2; ++i) frame();
  for (const auto& place : startPlaces_) ws_.openAt(place.file, place.line, place.column);
  startPlaces_.clear();
  for (;;) {
    if (nextScene_) {
      sayWhyTheSceneWaits();
      break;
    }
    if (window_.shouldClose()) {
      if (!ws_.anyDirty() || quitConfirmed_) {
        leaveBuildBehind();
        break;
      }
      // Unsaved edits: cancel the close and ask first.
      window_.cancelClose();
      askToQuit_ = true;
      framesPending_ = 2;
    }
    // Only a shader that reads time or frame, while time plays, needs frames
    // without input; otherwise the app sleeps and uses no CPU.
    const bool animated = time_.playing() && std::any_of(sessions_.begin(), sessions_.end(), [](const auto* s) {
                            return s->shaders().program().has("time") || s->shaders().program().has("frame");
                          });
    if (animated || framesPending_ > 0) {
      window_.pollEvents();
    } else {
      window_.waitEvents(0.0);  // until an event; the watcher posts one on a change
      // ImGui settles hover and focus one frame after the input that moved them.
      framesPending_ = std::max(framesPending_, 2);
    }
    frame();
    if (framesPending_ > 0) --framesPending_;
    if (imgui_.inputQueued()) framesPending_ = std::max(framesPending_, 1);
  }
  // Saved at each change already; at the end too, so the file is there to
  // be found (the View menu names it) even when nothing was changed.
  panels_.save();
  for (const auto& m : panels_.takeMessages()) std::cerr << "ProgrammableShading: " << m << "\n";
  return 0;
}

void IdeApp::runFrame() {
  window_.pollEvents();
  frame();
  if (framesPending_ > 0) --framesPending_;
}

void IdeApp::frame() {
  const auto start = std::chrono::steady_clock::now();
  if (ws_.selectObject) selectObject(*ws_.selectObject);
  const bool rebuilt = pollObjects();
  if (finishProbeConversion(ws_)) framesPending_ = std::max(framesPending_, 2);
  stepSequence();
  // ImGui's frame starts before the scene is drawn: the layout, which gives
  // the scene its size, needs this frame's font and display sizes.
  imgui_.beginFrame();
  placePanels();
  const bool sceneDrawn = drawScene();
  if (sceneDrawn) {
    // The GPU draws the scene while the CPU lays out the panels; NVIDIA's
    // driver otherwise holds the commands until the swap, and the two came
    // in turn. On an H200 the IDE's fast frame went from 1.10-1.66 ms to
    // 0.81-0.95 ms (bench frames, bench/README.md).
    render::flushGpuWork();
    watchOverScene();
  }
  // A picture drawn in bands needs the next frames, input or not; one that
  // is no longer wanted (its inputs went back to what is shown) does not.
  // Two: run() counts this frame off as soon as it returns.
  if (sceneDrawn && sceneView_.midway()) framesPending_ = std::max(framesPending_, 2);
  drawPanels();
  replayInput();
  syncObjectMesh();  // after the Mesh menu, `t` and the OBJ dialog
  drawQuitDialog();
  int width = 0, height = 0;
  window_.framebufferSize(width, height);
  render::clearWindowFramebuffer(window_.framebuffer(), width, height);
  imgui_.endFrame();
  openUploadsOnceShown();
  if (itemMap_) writeItemMap();
  if (exportPending_) runPendingExport();
  if (screenshotPending_) saveScreenshot();
  if (rebuilt) render::finishGpuWork();  // the latency ends when the frame exists
  window_.swapBuffers();
  if (rebuilt)
    for (live::SceneSession* s : sessions_) s->shaders().markPresented();
  const auto end = std::chrono::steady_clock::now();
  stats_.frameDone(start, end);
  if (frameLog_)
    frameLog_->write({std::chrono::duration<double, std::milli>(end - start).count(), sceneDrawn,
                      sceneView_.framesDrawn(), sceneView_.shownDivisor(), sceneView_.lastFullMs(),
                      texturesLoading(), sceneSize_.first, sceneSize_.second});
}

void IdeApp::openUploadsOnceShown() {
  ++uiFrames_;
  // This runs before the frame's swap: from the second UI frame on, the
  // first one, whose scene image was drawn at the Viewport's laid-out size,
  // is on screen with the panels around it. Or after a few UI frames, for
  // a layout whose Viewport draws nothing.
  const bool sceneOnScreen = uiFrames_ >= 2 && sceneView_.framesDrawn() > 0 && sceneView_.shownDivisor() == 1 &&
                             sceneSize_ == std::pair(viewportWidth_, viewportHeight_);
  if (uploadsHeld_ && (sceneOnScreen || uiFrames_ >= kFramesBeforeUploads)) {
    uploadsHeld_ = false;
    for (live::SceneSession* s : sessions_) s->holdTextureUploadsAbove(live::TextureLoader::kHoldNone);
    framesPending_ = std::max(framesPending_, 1);  // the worker's wake-up may have come and gone: upload next frame
  }
}

bool IdeApp::texturesLoading() const {
  return std::any_of(sessions_.begin(), sessions_.end(), [](const live::SceneSession* s) {
    return s->textureState(live::TextureSlot::NormalMap) == live::TextureState::Loading ||
           s->textureState(live::TextureSlot::LightProbe) == live::TextureState::Loading;
  });
}

void IdeApp::finishTextures() {
  // An export or a screenshot is the picture as it will be, not a placeholder.
  for (live::SceneSession* s : sessions_)
    for (const auto& e : s->finishTextures())
      if (!e.status) ws_.imageErrors.push_back(e.status.error());
}

void IdeApp::writeItemMap() {
  // What GUI tests wait for and no widget shows as a label.
  for (const auto& tab : ws_.tabs) {
    const TextPlace at = tab.editor.cursor();
    itemMap_->state("tab " + tab.buffer.path().filename().string(),
                    "dirty=" + std::to_string(tab.buffer.dirty()) + " conflict=" + std::to_string(tab.buffer.inConflict()) +
                        " revision=" + std::to_string(tab.buffer.diskRevision()) + " line=" + std::to_string(at.line) +
                        " column=" + std::to_string(at.column) + " deleted=" + std::to_string(tab.deletedOnDisk));
  }
  itemMap_->state("viewport", std::string("fast=") + std::to_string(ws_.viewport.fast) +
                                 " samples=" + std::to_string(ws_.viewport.samples()));
  itemMap_->state("mesh", std::string("kind=") + std::string(meshName(ws_.mesh)) +
                             " revision=" + std::to_string(ws_.scene->meshRevision()) +
                             " failed=" + std::to_string(ws_.meshFailed));
  const live::SceneSession& shown = *ws_.scene;
  for (const auto& e : shown.shaders().uniforms().entries()) {
    if (!live::isTextureSlot(e)) continue;
    const live::UserTexture* slot = shown.userTextures().find(e.name);
    itemMap_->state("texture " + e.name,
                    "file=" + (slot != nullptr ? slot->file.filename().string() : std::string()) +
                        " revision=" + std::to_string(shown.texturesRevision()) +
                        " error=" + std::to_string(slot != nullptr && !slot->error.empty()));
  }
  const auto& shaders = shown.shaders();
  int errors = 0;
  for (const auto& d : shaders.lastOutcome().diagnostics) errors += d.severity == live::Severity::Error;
  itemMap_->state("shaders", "builds=" + std::to_string(shaders.buildCount()) +
                                 " ok=" + std::to_string(shaders.history().empty() ? 0 : shaders.history().back().ok) +
                                 " errors=" + std::to_string(errors) +
                                 " fallback=" + std::to_string(shaders.state() == live::ProgramState::Fallback) +
                                 " thread=" + std::to_string(!shaders.history().empty() &&
                                                             shaders.history().back().buildThreadMs.has_value()) +
                                 " building=" + std::to_string(ws_.reloader->buildPending()));
  // The Log's rows that are not the build's diagnostics, as the panel
  // lists them, on one line: what the hostile-input tests read.
  std::string messages;
  for (const LogRow& row : otherLogRows(ws_)) {
    std::string text = row.text;
    std::replace_if(text.begin(), text.end(), [](char c) { return c == '\n' || c == '\t'; }, ' ');
    messages += (messages.empty() ? "" : " | ") + std::string(row.kind) + ": " + text;
  }
  itemMap_->state("log messages", messages);
  itemMap_->state("banner", bannerText());
  itemMap_->state("textures",
                  std::string("normalMap=") + live::stateName(shown.textureState(live::TextureSlot::NormalMap)) +
                      " lightProbe=" + live::stateName(shown.textureState(live::TextureSlot::LightProbe)) +
                      " revision=" + std::to_string(shown.texturesRevision()) +
                      " lightProbeFile=" + shown.texturePath(live::TextureSlot::LightProbe).filename().string() +
                      " uploads=" + (uploadsHeld_ ? "held" : "open"));
  if (objects_ != nullptr) {
    std::string rows;
    for (const auto& row : ws_.objects)
      rows += (rows.empty() ? "" : ",") + row.name + ":" + (!row.builds ? "failed" : row.dropped ? "dropped" : "ok");
    itemMap_->state("objects", "selected=" + std::to_string(selected_) + " rows=" + rows);
  }
  itemMap_->endFrame();
}

bool IdeApp::drawScene() {
  params_.time = float(time_.advance(std::chrono::steady_clock::now()));
  const live::SceneInputs inputs = sceneInputs();
  // Typing, scrolling and clicking change none of the inputs: the Viewport
  // shows the last image again, and the UI frame costs only the UI.
  const live::ScenePlan plan = sceneView_.plan(inputs, controls_.dragging() || uniformDrag_);
  if (!plan.draw) return false;
  sceneSize_ = {inputs.width, inputs.height};
  const live::MeshKind mesh = objects_ != nullptr ? objects_->objects().front()->mesh : ws_.mesh;
  render::FrameInputs in{first().shaders().program(), first().mesh(mesh), camera_, params_, first().textures()};
  in.frame = first().shaders().nextFrame();
  in.mouse = shaderMouse_.value();
  in.model = firstModel();
  // Each object counts its own program's frames (the contract's `frame`).
  const std::vector<render::ObjectDraw> more =
      objects_ != nullptr ? objects_->drawsAfterFirst(params_.time) : std::vector<render::ObjectDraw>{};
  in.more = more;
  return sceneView_.draw(in, userUniforms(), inputs, plan);
}

void IdeApp::placePanels() {
  panels_.place(imgui_.scale());
  // The Viewport's size is known before any panel is drawn (the layout is
  // numbers, ui/panel_layout.h), so the first scene frame is drawn once, at
  // its final size, in the very frame that first shows the Viewport. What
  // the panel reports afterwards only confirms it (drawPanels()).
  const ImGuiViewport* main = ImGui::GetMainViewport();
  const PanelRect r = viewportOnly_ ? PanelRect{main->Pos.x, main->Pos.y, main->Size.x, main->Size.y}
                                    : panels_.windowRect(Panel::Viewport);
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const int width = int(r.width * scale.x + 0.5f), height = int(r.height * scale.y + 0.5f);
  if ((viewportOnly_ || panels_.shows(Panel::Viewport)) && width > 0 && height > 0) {
    viewportWidth_ = width;
    viewportHeight_ = height;
  }
  // Images decoded by now, if small, are uploaded in time for that frame;
  // drawing it once with a placeholder and again with the image would cost
  // a frame more, and llvmpipe compiles the shader again for the new
  // texture format.
  if (!std::exchange(viewportSettled_, true))
    for (live::SceneSession* s : sessions_) s->holdTextureUploadsAbove(kFirstFrameUploadTexels);
}

live::SceneInputs IdeApp::sceneInputs() const {
  // Every object's inputs: a sum of revisions grows when any one does.
  bool readsTime = false, readsFrame = false;
  live::SceneInputs in;
  in.camera = camera_.pose();
  in.mesh = ws_.mesh;
  in.meshRevision = meshChanges_;
  for (const live::SceneSession* s : sessions_) {
    const auto& shaders = s->shaders();
    readsTime = readsTime || shaders.program().has("time");
    readsFrame = readsFrame || shaders.program().has("frame");
    in.meshRevision += s->meshRevision();
    in.uniformsRevision += shaders.uniforms().revision();
    in.programRevision += shaders.programRevision();
    in.texturesRevision += s->texturesRevision();
  }
  in.uniformsRevision += fixedFunctionRevision_;
  in.width = std::max(1, viewportWidth_);
  in.height = std::max(1, viewportHeight_);
  in.samples = ws_.viewport.samples();
  in.floatColour = ws_.viewport.floatColour();
  in.mouse = shaderMouse_.value();
  in.time = readsTime ? params_.time : 0.0f;
  in.animated = time_.playing() && (readsTime || readsFrame);
  in.countsFrames = readsFrame;
  return in;
}

render::UniformHook IdeApp::userUniforms() const {
  // The fallback program has none of the user's uniforms to set.
  if (first().shaders().state() == live::ProgramState::Fallback) return {};
  return [this](const gl::Program& program) { first().shaders().uniforms().apply(program); };
}

std::string IdeApp::bannerText() const {
  if (!waitNote_.empty()) return waitNote_;
  const auto& shaders = ws_.scene->shaders();
  if (shaders.state() == live::ProgramState::Good && objects_ != nullptr)
    for (const auto& row : ws_.objects) {
      if (!row.builds)
        return "'" + row.name + "' failed to build: showing its last good version. Select it in the Shaders panel.";
      if (row.dropped)
        return "'" + row.name + "' was too slow for the watchdog: the fallback draws it until its next good save.";
    }
  std::string failed;
  for (const auto& d : shaders.lastOutcome().diagnostics) {
    if (d.severity == live::Severity::Error && !d.file.empty()) {
      failed = std::filesystem::path(d.file).filename().string();
      break;
    }
  }
  const bool named = !failed.empty();
  if (!named) failed = "the shaders";
  switch (shaders.state()) {
    case live::ProgramState::Good: return {};
    case live::ProgramState::StaleAfterError:
      return failed + " failed to build: showing the last good version. See the Log.";
    case live::ProgramState::Fallback:
      if (!shaders.droppedWhy().empty())
        return "the watchdog stopped these shaders (a frame took too long): showing the error pattern until they "
               "build again. See the Log.";
      return failed + (named ? " has" : " have") + " never built: showing the error pattern. See the Log.";
  }
  return {};
}

void IdeApp::toggleViewportOnly() {
  viewportOnly_ = !viewportOnly_;
  focusViewport_ = true;  // its keys apply at once, without a click first
  framesPending_ = std::max(framesPending_, 2);
}

void IdeApp::drawPanels() {
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) uniformDrag_ = false;
  // ImGui sees every key, whichever widget has focus; Escape quits (the
  // handout's key), so F11 is the way back too.
  if (compat::pressed(compat::Key::F11, false)) toggleViewportOnly();
  if (!viewportOnly_) {
    MenuContext menu{ws_, files_, imgui_, panels_};
    MainMenuView menuShown = menuView(menu);
    if (objects_ != nullptr) menuShown.sceneFile = objects_->scene().path;
    menuShown.examples = examples_;
    const MenuAction action = drawMainMenu(menuShown);
    if (action.kind == MenuAction::Kind::ViewportOnly) {
      toggleViewportOnly();
    } else if (action.kind == MenuAction::Kind::OpenScene) {
      openScene(action.file);
      framesPending_ = std::max(framesPending_, 2);
    } else if (action.kind == MenuAction::Kind::SaveScene) {
      saveScene();
      framesPending_ = std::max(framesPending_, 2);
    } else if (dispatchMenu(action, menu)) {
      framesPending_ = std::max(framesPending_, 2);  // the panels move or change: draw them again
    }
  }
  dropTargets_ = {};
  // Each panel's window at its place in the layout (ui/panel_window.h),
  // drawn only while it is its area's selected tab.
  if (!viewportOnly_ && panels_.drawTabs()) framesPending_ = std::max(framesPending_, 3);
  ViewportView view;
  view.textureId = sceneView_.textureId();
  view.banner = bannerText();
  view.bannerIsError = !view.banner.empty() && waitNote_.empty();
  view.focusOnFirstFrame = focusViewport_;
  view.alone = viewportOnly_;
  ViewportFrame vf;
  if (viewportOnly_ || panels_.shows(Panel::Viewport)) {
    focusViewport_ = false;
    if (!viewportOnly_) panels_.placeNext(Panel::Viewport);
    vf = drawViewportPanel(view);
  }
  viewport_ = vf;
  if (vf.pixelWidth > 0 && vf.pixelHeight > 0 &&
      (vf.pixelWidth != viewportWidth_ || vf.pixelHeight != viewportHeight_)) {
    viewportWidth_ = vf.pixelWidth;
    viewportHeight_ = vf.pixelHeight;
    framesPending_ = std::max(framesPending_, 2);  // draw again at the new size
  }
  if (viewportOnly_) return;
  drawOtherPanels();
  panels_.placeStatus();
  drawStatusBar(stats_,
                {sceneView_.framesDrawn(), sceneView_.shownDivisor(), sceneView_.lastFullMs(), ws_.viewport.fast,
                 ws_.reloader->buildPending()},
                ws_.scene->shaders());
  panels_.drawSplitters();  // over the panels' edges
  if (files_.dropsQueued()) files_.handleDrops(ws_, dropTargets_);
  files_.draw(ws_);
}

void IdeApp::drawOtherPanels() {
  if (panels_.shows(Panel::Log)) {
    panels_.placeNext(Panel::Log);
    drawLogPanel(ws_, showRawLog_);
  }
  if (panels_.shows(Panel::Shaders)) {
    panels_.placeNext(Panel::Shaders);
    if (const auto request = drawShadersPanel(ws_); request != ShadersPanelRequest::None)
      files_.browseForStage(ws_, request == ShadersPanelRequest::BrowseVertex);
  }
  if (panels_.shows(Panel::Uniforms)) {
    panels_.placeNext(Panel::Uniforms);
    drawRightColumnTabs();
  }
  if (ws_.textureBrowse) {
    files_.browseForTexture(ws_, *ws_.textureBrowse);
    ws_.textureBrowse.reset();
  }
  ws_.codeFont = imgui_.codeFont();
  if (panels_.shows(Panel::Editor)) {
    panels_.placeNext(Panel::Editor);
    drawEditorPanel(ws_);
  }
}

void IdeApp::drawQuitDialog() {
  if (askToQuit_) {
    ImGui::OpenPopup("Unsaved changes");
    askToQuit_ = false;
  }
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  // The same question for quitting and for opening another scene.
  const bool forScene = sceneAsked_.has_value();
  const auto go = [&] {
    if (forScene)
      nextScene_ = sceneAsked_;
    else
      window_.requestClose();
    quitConfirmed_ = true;
  };
  ImGui::TextUnformatted(forScene ? "Some files have unsaved edits. Open the scene anyway?"
                                  : "Some files have unsaved edits. Quit anyway?");
  if (item::Button(forScene ? "Save all and open" : "Save all and quit")) {
    if (ws_.saveAll()) go();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (item::Button(forScene ? "Open without saving" : "Quit without saving")) {
    go();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (item::Button("Cancel")) {
    sceneAsked_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void IdeApp::apply(ViewerAction action) {
  switch (action) {
    case ViewerAction::None: break;
    case ViewerAction::Redraw: framesPending_ = std::max(framesPending_, 1); break;
    case ViewerAction::ToggleMesh:
      // The handout's key: the plane and the teapot (the Mesh menu has the rest).
      ws_.mesh = ws_.mesh == live::MeshKind::Plane ? live::MeshKind::Teapot : live::MeshKind::Plane;
      framesPending_ = std::max(framesPending_, 1);
      break;
    case ViewerAction::Screenshot: screenshotPending_ = true; break;
    case ViewerAction::Quit: window_.requestClose(); break;
  }
}

void IdeApp::saveScreenshot() {
  screenshotPending_ = false;
  // The handout's screenshot is the scene at the window's framebuffer size,
  // rendered offscreen for it rather than cut out of the UI; it goes
  // through the export path so that it carries the scene record too.
  int width = 0, height = 0;
  window_.framebufferSize(width, height);
  finishTextures();
  auto written = exportScreenshot(exportScene(), {width, height});
  if (!written) {
    std::cerr << "ProgrammableShading: screenshot failed: " << written.error() << "\n";
    return;
  }
  std::cout << "saved " << written->string() << " (" << std::max(1, width) << "x" << std::max(1, height) << ")"
            << std::endl;
}

ExportScene IdeApp::exportScene() const {
  return {first(), ws_.mesh, camera_, params_, userUniforms(), samples_, objects_};
}

void IdeApp::drawRightColumnTabs() {
  // drawUniformsPanel opens the "Uniforms" window itself; ImGui appends a
  // later Begin of the same name to the same window, so the tab bar goes in
  // first and the chosen tab's contents follow it.
  // The Export tab's grid is wider than a narrow column: it scrolls sideways.
  const ImGuiWindowFlags flags = kPanelWindowFlags | ImGuiWindowFlags_HorizontalScrollbar;
  bool exportTab = false;
  if (ImGui::Begin(panel::kUniforms, nullptr, flags) && ImGui::BeginTabBar("##rightColumn")) {
    if (item::BeginTabItem("Uniforms")) ImGui::EndTabItem();
    if (item::BeginTabItem("Export")) {
      exportTab = true;
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
  if (!exportTab) {
    if (drawUniformsPanel(ws_, time_, &dropTargets_, &params_)) {
      ++fixedFunctionRevision_;  // the light or material may have changed: draw again
      framesPending_ = std::max(framesPending_, 2);
      if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) uniformDrag_ = true;  // a slider, not a typed value
    }
    return;
  }
  ExportPanelView view;
  view.viewport = {viewportWidth_, viewportHeight_};
  window_.framebufferSize(view.window.width, view.window.height);
  view.running = sequence_.progress();
  ExportAction action = ExportAction::None;
  if (ImGui::Begin(panel::kUniforms, nullptr, flags)) action = drawExportControls(exportPanel_, view);
  ImGui::End();
  handleExport(action);
}

void IdeApp::handleExport(ExportAction action) {
  switch (action) {
    case ExportAction::None: return;
    case ExportAction::Still:
      exportPanel_.clampNote.clear();
      exportPending_ = true;
      break;
    case ExportAction::StartSequence:
      finishTextures();
      if (auto started = sequence_.start(exportScene(), exportPanel_.settings, {viewportWidth_, viewportHeight_}))
        exportPanel_.sequence = {};
      else
        exportPanel_.sequence = {started.error(), true};
      reportExport("sequence", exportPanel_.sequence);
      break;
    case ExportAction::CancelSequence: sequence_.cancel(); break;
  }
  framesPending_ = std::max(framesPending_, 2);
}

void IdeApp::runPendingExport() {
  exportPending_ = false;
  finishTextures();
  const ExportSettings& settings = exportPanel_.settings;
  if (settings.source == SourceChoice::WindowWithUi) {
    int width = 0, height = 0;
    window_.framebufferSize(width, height);
    exportPanel_.still = exportWindow(exportScene(), settings, window_.framebuffer(), {width, height});
  } else {
    exportPanel_.still = exportSceneStill(exportScene(), settings, {viewportWidth_, viewportHeight_});
  }
  reportExport("export", exportPanel_.still);
  framesPending_ = std::max(framesPending_, 2);  // show the outcome
}

void IdeApp::reportExport(const char* what, const ExportOutcome& outcome) {
  ws_.exportNote = outcome.text;
  ws_.exportFailed = outcome.failed;
  if (!outcome.text.empty())
    (outcome.failed ? std::cerr : std::cout) << "ProgrammableShading: " << what << ": " << outcome.text << std::endl;
}

void IdeApp::stepSequence() {
  if (!sequence_.running()) return;
  // Keep the loop awake until the last frame is written; a few frames per
  // UI frame keep the window (and Cancel) responsive meanwhile.
  framesPending_ = std::max(framesPending_, 2);
  if (auto done = sequence_.step(std::chrono::milliseconds(30))) {
    exportPanel_.sequence = *done;
    reportExport("sequence", exportPanel_.sequence);
  }
}

}  // namespace ps::ui
