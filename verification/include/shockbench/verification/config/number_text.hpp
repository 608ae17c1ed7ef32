#pragma once
// Numbers as text, in the two forms the outputs use: exact (every file a tool reads back) and
// short (what people read), so that no file prints a number its own way.

#include <string>

namespace shockbench::verification {

// 17 significant digits: reads back as the same double (results files, hashes, CSV).
std::string exact_text(double v);
// printf's %g, six significant digits: tables, messages, labels.
std::string short_text(double v);
// One number through a printf format of one conversion ("%.3e", "%6.1f").
std::string formatted(const char* format, double v);

}  // namespace shockbench::verification
