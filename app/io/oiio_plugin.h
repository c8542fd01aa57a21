#pragma once
// Finds and loads the OpenImageIO plugin (oiio_abi.h) when a file needs it.
//
// Where it looks, in order: the file PS_OIIO_PLUGIN names, and nothing else,
// when that variable is set (tests point it at a missing path); else
// ps_oiio.so next to the executable (the build puts it beside
// build/app/ProgrammableShading), in ../lib/ProgrammableShading from it (an
// installed copy), and where this build made it (for test binaries in other
// folders).
//
// No state of ours: dlopen() with RTLD_NODELETE keeps the module loaded once
// it has been, and a second dlopen() of it is only a look-up in the dynamic
// loader's list, so each need simply loads it again.
#include <filesystem>
#include <string>
#include <vector>

#include "base/result.h"
#include "io/oiio_abi.h"

namespace ps::io::detail {

inline constexpr const char* kPluginVariable = "PS_OIIO_PLUGIN";
inline constexpr const char* kPluginFileName = "ps_oiio.so";

// The places above, in order.
std::vector<std::filesystem::path> pluginCandidates();

// The backend, or why there is none, in words that name `need` (the format
// or file kind that needed OpenImageIO: "OpenEXR", "TIFF", "CMYK JPEG").
Result<const plugin::OiioBackend*> oiioBackend(const std::string& need);

}  // namespace ps::io::detail
