#pragma once
// The few things a window's frame needs from GL besides the scene: the UI
// layer calls no gl* itself, so it asks for these here.
#include "base/result.h"
#include "base/image.h"

namespace ps::render {

// Binds the window's framebuffer (0 on screen, an object offscreen:
// platform::Window::framebuffer()), sets the viewport and clears it.
void clearWindowFramebuffer(unsigned framebuffer, int width, int height);

// Waits until the GPU has finished everything queued, so a reload's latency
// ends when the frame really exists and not when it was merely submitted.
void finishGpuWork();

// Sends what is queued to the GPU without waiting for it. A driver may hold
// a frame's commands until the swap, so the GPU would sit idle while the
// CPU lays out the panels after the scene's draw, then do both in turn.
void flushGpuWork();

// What the window's back buffer holds now (the scene and the UI drawn over
// it), before the swap: RGBA floats, top row first, alpha 1 (the window is
// opaque whatever its buffer's alpha says). Fails in words on an empty size
// or a GL error.
Result<Image> readWindowPixels(unsigned framebuffer, int width, int height);

}  // namespace ps::render
