// SHA-256 (FIPS 180-4) of a file, for the reproducibility record of a plugin
// library (summary.json, the sweep journal). Written here in a hundred lines
// rather than taken from OpenSSL, which vppsim would link for nothing else.
#pragma once

#include <string>

namespace vppsim {

// 64 lowercase hex digits of the SHA-256 of bytes.
std::string sha256Hex(const std::string& bytes);
// Of a file's bytes; std::runtime_error when it cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace vppsim
