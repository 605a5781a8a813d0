// SHA-256 (FIPS 180-4) of a file's content, for the scene hashes of a run folder's manifest.
// Self-contained (~80 lines): the one digest the benchmark needs does not justify linking
// libcrypto; tests/benchmark/sha256_test.cpp checks it against the standard's test vectors.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace segman::benchmark {

/// The digest of `data` as 64 lowercase hex digits.
std::string sha256_hex(std::string_view data);
/// The digest of the file's bytes; InputError naming the file when it cannot be read.
std::string sha256_of_file(const std::filesystem::path& file);

}  // namespace segman::benchmark
