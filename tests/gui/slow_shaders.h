#pragma once
// Fragment shaders that are slow on purpose, for the GUI tests of what the
// window does about them (the build thread, the watchdog).
#include <unistd.h>

#include <chrono>
#include <string>

namespace ps::test {

// Slow to compile: each line one more dependent step, each unique, so that
// nothing folds away (1500 lines: about 6 s of compile and code generation
// on llvmpipe here). Every call's text is new to the driver's shader cache
// (a name made of this process, a count and the clock), so a second run of
// a test, or a second test of the run, is as slow as the first. (It once
// differed only by the clock's second modulo 1000, and a run here met a
// cached copy.)
inline std::string slowToCompile(int statements) {
  static int made = 0;
  const std::string unique = std::to_string(::getpid()) + "_" + std::to_string(++made) + "_" +
                             std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  std::string text = "#version 330 core\nout vec4 fragColor;\nvoid main() {\n    float unique_" + unique +
                     " = 0.001;\n    vec3 c = vec3(gl_FragCoord.xy * unique_" + unique + ", 0.5);\n";
  for (int i = 0; i < statements; ++i)
    text += "    c = sin(c * " + std::to_string(1.0 + i * 1e-4) + " + vec3(" + std::to_string(i % 7 * 0.01) + ", " +
            std::to_string(i % 5 * 0.01) + ", " + std::to_string(i % 3 * 0.01) + ")).zxy;\n";
  return text + "    fragColor = vec4(c, 1.0);\n}\n";
}

// Slow to draw: `sines` dependent sines a pixel (a thousand over the plane at
// full quality is a few seconds a frame on llvmpipe). Red, never magenta.
inline std::string slowToDraw(int sines) {
  return "#version 330 core\nout vec4 fragColor;\nvoid main() {\n    float a = 0.0;\n    for (int i = 0; i < " +
         std::to_string(sines) +
         "; ++i) a += sin(a + float(i) * 0.001 + gl_FragCoord.x * 0.01);\n"
         "    fragColor = vec4(fract(a), 0.0, 0.0, 1.0);\n}\n";
}

}  // namespace ps::test
