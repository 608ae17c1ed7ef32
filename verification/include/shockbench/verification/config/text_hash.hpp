#pragma once
// FNV-1a (64 bit) of a text, as 16 hex digits: the stable, dependency-free hash behind the
// configuration hash (--resume), the run cache's folder names and the suite's override suffix.
// FNV-1a is a running hash, so hashing a concatenation equals hashing its pieces in order.

#include <string>
#include <string_view>

namespace shockbench::verification {

std::string fnv1a_hex(std::string_view text);

}  // namespace shockbench::verification
