// ps_startup_floor: the floor `bench startup` holds `render` to. The
// plainest process that does what `ProgrammableShading render --size 64x64
// --samples 0 --out x.png` must: start EGL, compile the scene's two shaders,
// draw the same 131,072-triangle plane (256x256 quads, the same vertex
// layout) once, read the pixels back and write them as a PNG. Raw EGL, GL
// (through GLVND's libOpenGL) and libpng; none of the program's code, no
// error recovery beyond saying what failed.
//
// Built a second time with PS_FLOOR_WINDOW as ps_window_floor, the floor for
// the window's first frame: a 640x480 GLFW window instead of EGL, the same
// draw into it, one buffer swap, and no file.
//
//   ps_startup_floor VERT FRAG OUT.png
//   ps_window_floor VERT FRAG OUT.png   (OUT unused)
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
#include <png.h>
#ifdef PS_FLOOR_WINDOW
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#endif

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string slurp(const char* file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

GLuint compile(GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  return shader;
}

[[maybe_unused]] bool writePng(const char* file, int w, int h, const std::vector<unsigned char>& rgba) {
  std::FILE* f = std::fopen(file, "wb");
  if (f == nullptr) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = h - 1; y >= 0; --y) png_write_row(png, rgba.data() + std::size_t(y) * w * 4);  // GL rows are bottom first
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return std::fprintf(stderr, "usage: ps_startup_floor VERT FRAG OUT.png\n"), 2;
#ifdef PS_FLOOR_WINDOW
  if (!glfwInit()) return std::fprintf(stderr, "no GLFW\n"), 1;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(640, 480, "ps_window_floor", nullptr, nullptr);
  if (window == nullptr) return std::fprintf(stderr, "no window\n"), 1;
  glfwMakeContextCurrent(window);
#else
  auto platformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (eglInitialize(display, nullptr, nullptr) != EGL_TRUE || eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
    return std::fprintf(stderr, "no EGL\n"), 1;
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    return std::fprintf(stderr, "no GL 3.3 core context\n"), 1;
#endif

  const int kQuads = 256;
#ifdef PS_FLOOR_WINDOW
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
#else
  const int width = 64, height = 64;
  GLuint fbo, colour, depth;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
#endif

  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, slurp(argv[1])));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, slurp(argv[2])));
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) return std::fprintf(stderr, "the shaders do not link\n"), 1;
  glUseProgram(program);
  // Looking down at the plane (y = 0, x and z in [-1, 1]).
  const float mvp[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glUniformMatrix4fv(glGetUniformLocation(program, "mvp"), 1, GL_FALSE, mvp);
  glUniformMatrix4fv(glGetUniformLocation(program, "modelMatrix"), 1, GL_FALSE, identity);

  // position, normal, uv, tangent: 12 floats a vertex, as the program's plane.
  std::vector<float> vertices;
  for (int j = 0; j <= kQuads; ++j)
    for (int i = 0; i <= kQuads; ++i) {
      const float u = float(i) / kQuads, v = float(j) / kQuads;
      vertices.insert(vertices.end(), {2 * u - 1, 0, 2 * v - 1, 0, 1, 0, u, v, 1, 0, 0, 1});
    }
  std::vector<GLuint> indices;
  for (int j = 0; j < kQuads; ++j)
    for (int i = 0; i < kQuads; ++i) {
      const GLuint a = GLuint(j * (kQuads + 1) + i), b = a + 1, c = a + kQuads + 1, d = c + 1;
      indices.insert(indices.end(), {a, c, b, b, c, d});
    }
  GLuint vao, buffers[2];
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLuint)), indices.data(), GL_STATIC_DRAW);
  const int sizes[] = {3, 3, 2, 4}, offsets[] = {0, 3, 6, 8};
  for (GLuint a = 0; a < 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, 12 * sizeof(float),
                          reinterpret_cast<const void*>(std::size_t(offsets[a]) * sizeof(float)));
  }

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
#ifdef PS_FLOOR_WINDOW
  glfwSwapBuffers(window);
  glFinish();
  glfwDestroyWindow(window);
  glfwTerminate();
#else
  std::vector<unsigned char> rgba(std::size_t(width) * height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (!writePng(argv[3], width, height, rgba)) return std::fprintf(stderr, "cannot write %s\n", argv[3]), 1;
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglTerminate(display);
#endif
  return 0;
}
