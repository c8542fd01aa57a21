#pragma once
// The four ways editors save a file, as `bench reload` does them, an undo
// (a save back to a text seen before), and the content each save writes.
#include <cstdint>
#include <filesystem>
#include <string>

#include "base/result.h"

namespace ps::bench {

enum class SaveStyle { InPlace, Rename, Pieces, Recreate, Undo };
inline constexpr SaveStyle kStyles[] = {SaveStyle::InPlace, SaveStyle::Rename, SaveStyle::Pieces, SaveStyle::Recreate,
                                        SaveStyle::Undo};

const char* styleKey(SaveStyle s);    // "in_place": for the JSON
const char* styleLabel(SaveStyle s);  // "in place (truncate, write, close)": for the table

// Writes `text` to `path`, which exists, the way `style` does:
//   InPlace   open with O_TRUNC, one write, close;
//   Rename    a temporary file beside it, fsync, rename over it (the app's own editor);
//   Pieces    open with O_TRUNC, three writes 2 ms apart, close;
//   Recreate  unlink, then create and write a new file;
//   Undo      as InPlace (what changes is the text: savedText()).
Status save(SaveStyle style, const std::filesystem::path& path, const std::string& text);

// `base` with a comment naming the run, style and save (so that no two saves,
// even across runs, give the driver's shader cache a hit) and a different
// colour factor (so that the program really differs). For Undo, save N
// writes the text of save N % 2: from the third on, each is a text the
// driver's cache holds, and each still differs from the one before.
std::string savedText(const std::string& base, std::uint32_t run, SaveStyle style, int save);

}  // namespace ps::bench
