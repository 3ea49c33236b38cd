#pragma once
/// \file
/// The jelly_cube command line: parses the options, simulates, renders, writes the PNG (or a PNG
/// sequence and, with ffmpeg on PATH, an MP4 and a GIF). main() only calls RunProgram, so the
/// tests run the very same code path.

#include <iosfwd>

namespace jelly {

/// Runs the program as `jelly_cube argv[1..]`; the report goes to out, errors to err. Returns
/// 0 on success, 1 when the run failed (rendering, writing, a blown-up simulation), 2 for bad
/// options. Nothing is written unless the run succeeds: images go to temporaries beside their
/// targets and are renamed into place only at the end; a failed run removes only its temporaries.
int RunProgram(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace jelly
