#include "io/probe_convert.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "io/image_io.h"
#include "base/probe_mapping.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace ps::io {

namespace {

struct Level {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> texels;  // rows top to bottom
};

// Halves one axis with an exact box filter; an odd size gives each output
// texel a fractional share of the middle input texel, so no texel counts twice.
Level halve(const Level& src, bool alongU) {
  const int n = alongU ? src.width : src.height;
  const int m = std::max(1, n / 2);
  const double step = double(n) / m;
  std::vector<std::vector<std::pair<int, float>>> taps(m);  // source index, share
  for (int i = 0; i < m; ++i) {
    const double lo = i * step, hi = (i + 1) * step;
    for (int j = int(lo); j < n && j < hi; ++j)
      taps[i].emplace_back(j, float((std::min(hi, j + 1.0) - std::max(lo, double(j))) / step));
  }
  Level dst{alongU ? m : src.width, alongU ? src.height : m, {}};
  dst.texels.resize(std::size_t(dst.width) * dst.height);
  for (int y = 0; y < dst.height; ++y)
    for (int x = 0; x < dst.width; ++x) {
      glm::vec3 sum(0.0f);
      for (const auto& [j, w] : taps[alongU ? x : y])
        sum += w * src.texels[alongU ? std::size_t(y) * src.width + j : std::size_t(j) * src.width + x];
      dst.texels[std::size_t(y) * dst.width + x] = sum;
    }
  return dst;
}

// Levels (ku, kv) of the source, k halvings along each axis. Equirect
// footprints are long in u near the poles and around the probe's rim, and a
// square mip level chosen by the long axis would smear them along the short one.
class RipMap {
 public:
  explicit RipMap(Level base) {
    std::vector<Level> column{std::move(base)};
    while (column.back().height > 1) column.push_back(halve(column.back(), false));
    countV_ = int(column.size());
    std::vector<std::vector<Level>> rows(column.size());
    for (std::size_t kv = 0; kv < column.size(); ++kv) {
      rows[kv].push_back(std::move(column[kv]));
      while (rows[kv].back().width > 1) rows[kv].push_back(halve(rows[kv].back(), true));
    }
    countU_ = int(rows[0].size());
    for (auto& row : rows)
      for (int ku = 0; ku < countU_; ++ku)
        levels_.push_back(std::move(row[std::min<std::size_t>(ku, row.size() - 1)]));
  }

  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }

  // lodU and lodV are log2 of the footprint in level-0 texels.
  glm::vec3 sample(glm::vec2 uv, float lodU, float lodV) const {
    const float lu = std::clamp(lodU, 0.0f, float(countU_ - 1));
    const float lv = std::clamp(lodV, 0.0f, float(countV_ - 1));
    const int u0 = int(lu), v0 = int(lv);
    const float fu = lu - float(u0), fv = lv - float(v0);
    // Most of the disc magnifies (level 0, no blending); skip the lookups
    // whose weight is zero.
    const auto alongU = [&](int kv) {
      const glm::vec3 a = bilinear(level(u0, kv), uv);
      return fu > 0.0f ? glm::mix(a, bilinear(level(u0 + 1, kv), uv), fu) : a;
    };
    const glm::vec3 a = alongU(v0);
    return fv > 0.0f ? glm::mix(a, alongU(v0 + 1), fv) : a;
  }

 private:
  const Level& level(int ku, int kv) const { return levels_[std::size_t(kv) * countU_ + ku]; }

  // Longitude wraps around the seam; latitude clamps at the poles.
  static glm::vec3 bilinear(const Level& l, glm::vec2 uv) {
    const float x = uv.x * l.width - 0.5f, y = (1.0f - uv.y) * l.height - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    // uv.x is in [0, 1], so x0 is at most one texel outside the row.
    const int x0 = int(fx) < 0 ? int(fx) + l.width : int(fx) >= l.width ? int(fx) - l.width : int(fx);
    const int x1 = x0 + 1 == l.width ? 0 : x0 + 1;
    const int y0 = std::clamp(int(fy), 0, l.height - 1), y1 = std::clamp(int(fy) + 1, 0, l.height - 1);
    const auto t = [&](int xx, int yy) { return l.texels[std::size_t(yy) * l.width + xx]; };
    const float ax = x - fx, ay = y - fy;
    return glm::mix(glm::mix(t(x0, y0), t(x1, y0), ax), glm::mix(t(x0, y1), t(x1, y1), ax), ay);
  }

  int countU_ = 0, countV_ = 0;
  std::vector<Level> levels_;  // index kv * countU_ + ku
};

Level rgbLevel(const ps::Image& image) {
  Level l{image.width, image.height, std::vector<glm::vec3>(std::size_t(image.width) * image.height)};
  for (std::size_t p = 0; p < l.texels.size(); ++p) {
    const float* px = &image.pixels[p * image.channels];
    l.texels[p] = image.channels >= 3 ? glm::vec3(px[0], px[1], px[2]) : glm::vec3(px[0]);
  }
  return l;
}

struct Mapped {
  glm::vec2 uv;  // equirect uv
  bool inside;   // within the ball's disc
};

// Points outside the disc stand in for the rim (direction -c), so that
// differences towards them measure a rim sub-pixel's reach.
Mapped mapSubPixel(glm::vec2 probeUv) {
  const auto d = ps::probeUvToDirection(probeUv);
  return {ps::directionToEquirectUv(d ? *d : glm::vec3(0.0f, 0.0f, -1.0f)), d.has_value()};
}

float wrapped(float du) { return du - std::round(du); }

// Fills output row y: maps the row's sub-pixel grid plus a one-sub-pixel
// border (for the differences), then filters each sub-pixel by its footprint.
void convertRow(const RipMap& map, int y, int size, int n, float gain, ps::Image& out) {
  const int fine = size * n, cols = fine + 2;
  std::vector<Mapped> grid(std::size_t(n + 2) * cols);
  for (int j = 0; j < n + 2; ++j)
    for (int i = 0; i < cols; ++i) {
      const float u = (float(i - 1) + 0.5f) / float(fine);
      const float v = 1.0f - (float(y * n + j - 1) + 0.5f) / float(fine);
      grid[std::size_t(j) * cols + i] = mapSubPixel({u, v});
    }
  const auto at = [&](int i, int j) -> const Mapped& { return grid[std::size_t(j) * cols + i]; };
  for (int x = 0; x < size; ++x) {
    glm::vec3 sum(0.0f);
    for (int sy = 1; sy <= n; ++sy)
      for (int sx = 1; sx <= n; ++sx) {
        const int i = x * n + sx;
        if (!at(i, sy).inside) continue;
        const glm::vec2 dx = at(i + 1, sy).uv - at(i - 1, sy).uv;
        const glm::vec2 dy = at(i, sy + 1).uv - at(i, sy - 1).uv;
        const float fu =
            0.5f * std::max(std::abs(wrapped(dx.x)), std::abs(wrapped(dy.x))) * float(map.width());
        const float fv = 0.5f * std::max(std::abs(dx.y), std::abs(dy.y)) * float(map.height());
        sum += map.sample(at(i, sy).uv, std::log2(std::max(fu, 1.0f)), std::log2(std::max(fv, 1.0f)));
      }
    const glm::vec3 c = sum * (gain / float(n * n));
    float* px = out.at(x, y);
    px[0] = c.r, px[1] = c.g, px[2] = c.b;
  }
}

float acesFitted(float x) {
  x = std::max(x, 0.0f);
  return std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

float srgbEncode(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

Result<ps::Image> equirectToProbe(const ps::Image& equirect, const ProbeSettings& settings) {
  if (equirect.empty()) return fail("the environment image is empty");
  if (settings.size < 1 || settings.size > 16384)
    return fail("probe size " + std::to_string(settings.size) + " is outside 1..16384");
  if (settings.samplesPerAxis < 1 || settings.samplesPerAxis > 16)
    return fail("samples per axis " + std::to_string(settings.samplesPerAxis) + " is outside 1..16");
  if (!std::isfinite(settings.exposure) || std::abs(settings.exposure) > 64.0f)
    return fail("exposure " + std::to_string(settings.exposure) + " is outside -64..64 stops");

  const RipMap map(rgbLevel(equirect));
  const float gain = std::exp2(settings.exposure);
  ps::Image out(settings.size, settings.size, 3);
  // Rows are independent; interleave them so that the cheap rows outside
  // the disc are shared out evenly. This thread takes stripe 0, and any
  // stripe whose thread cannot be started.
  const int stripes = int(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
  const auto stripe = [&](int t) {
    for (int y = t; y < settings.size; y += stripes)
      convertRow(map, y, settings.size, settings.samplesPerAxis, gain, out);
  };
  std::vector<std::thread> pool;
  int started = 1;
  for (; started < stripes; ++started) {
    try {
      pool.emplace_back(stripe, started);
    } catch (const std::system_error&) {
      break;
    }
  }
  for (int t = started; t < stripes; ++t) stripe(t);
  stripe(0);
  for (auto& th : pool) th.join();
  return out;
}

ps::Image toneMapToDisplay(const ps::Image& linear) {
  ps::Image out = linear;
  const bool hasAlpha = linear.channels == 2 || linear.channels == 4;
  for (std::size_t p = 0; p < out.pixels.size(); p += out.channels)
    for (int c = 0; c < out.channels; ++c) {
      float& v = out.pixels[p + c];
      const bool alpha = hasAlpha && c == out.channels - 1;
      v = alpha ? std::clamp(v, 0.0f, 1.0f)
                : std::clamp(srgbEncode(acesFitted(std::isnan(v) ? 0.0f : v)), 0.0f, 1.0f);
    }
  return out;
}

Status convertProbeFile(const std::filesystem::path& in, const std::filesystem::path& out,
                        const ProbeSettings& settings) {
  auto equirect = loadImage(in);
  if (!equirect) return fail(equirect.error());
  // A mirror-ball probe given by mistake (square) would convert to nonsense
  // without a word. Stitched panoramas are often a pixel or so off 2:1.
  const int off = std::abs(equirect->width - 2 * equirect->height);
  if (off > std::max(2, equirect->width / 100))
    return fail("cannot convert " + in.string() + ": it is " + std::to_string(equirect->width) + "x" +
                std::to_string(equirect->height) + ", and an equirectangular image is twice as wide as it is tall");
  auto probe = equirectToProbe(*equirect, settings);
  if (!probe) return fail("cannot convert " + in.string() + ": " + probe.error());
  return writeImage(out, isFloatFormat(out) ? *probe : toneMapToDisplay(*probe));
}

}  // namespace ps::io
