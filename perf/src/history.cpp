#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include <shockbench/perf/history.hpp>

namespace shockbench::perf {

namespace fs = std::filesystem;

PerfHistory read_perf_history(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error(dir.string() + ": history folder does not exist (record first with "
                             "`shockbench perf record`, or give --history DIR)");
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (!entry.is_regular_file()) continue;
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  PerfHistory history;
  for (const auto& f : files) {
    try {
      history.records.push_back(read_perf_record(f));
    } catch (const std::exception& e) {  // PerfRecordError, or anything else a bad file provokes
      history.skipped.push_back({f, e.what()});
    }
  }
  std::stable_sort(
      history.records.begin(), history.records.end(),
      [](const PerfRecord& a, const PerfRecord& b) { return a.recorded_at < b.recorded_at; });
  return history;
}

void report_skipped(const PerfHistory& history, std::ostream& out) {
  for (const auto& s : history.skipped)
    out << "skipped " << s.file.string() << ": " << s.reason << "\n";
}

std::vector<const PerfRecord*> by_commit_date(const PerfHistory& history) {
  std::vector<const PerfRecord*> out;
  for (const auto& r : history.records) out.push_back(&r);
  // ISO 8601 dates with offsets do not sort as text across time zones; git writes %cI in the
  // committer's zone, so compare the UTC instants.
  const auto key = [](const PerfRecord* r) {
    const auto it = r->context.find("git_commit_time");
    return (it != r->context.end() && it->is_number()) ? it->get<double>() : 0.0;
  };
  std::stable_sort(out.begin(), out.end(), [&](const PerfRecord* a, const PerfRecord* b) {
    if (key(a) != key(b)) return key(a) < key(b);
    return a->recorded_at < b->recorded_at;
  });
  return out;
}

std::string record_file_stem(std::string_view recorded_at, std::string_view commit, bool dirty) {
  // YYYY-MM-DDTHH:MM:SSZ -> YYYYMMDDTHHMMSSZ
  const bool ok = recorded_at.size() == 20 && recorded_at[4] == '-' && recorded_at[7] == '-'
                  && recorded_at[10] == 'T' && recorded_at[13] == ':' && recorded_at[16] == ':'
                  && recorded_at[19] == 'Z';
  if (!ok) {
    throw std::invalid_argument("recorded_at: '" + std::string(recorded_at)
                                + "' is not of the form YYYY-MM-DDTHH:MM:SSZ");
  }
  std::string stem;
  for (char c : recorded_at) {
    if (c != '-' && c != ':') stem += c;
  }
  std::string short_commit;
  for (char c : commit.substr(0, 10)) {
    short_commit += std::isxdigit(static_cast<unsigned char>(c)) ? c : '_';
  }
  if (short_commit.empty() || commit == "unknown") short_commit = "unknown";
  stem += "-" + short_commit;
  if (dirty) stem += "-dirty";
  return stem;
}

fs::path write_new_record(const fs::path& dir, std::string_view stem, std::string_view contents) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
  const fs::path temporary =
      dir / (std::string(".") + std::string(stem) + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(temporary.string() + ": cannot open for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, ec);
      throw std::runtime_error(temporary.string() + ": write failed");
    }
  }
  // link() fails when the target exists, so an existing record is never replaced, even by a
  // concurrent recorder; the temporary is hidden (leading dot), so readers ignore it meanwhile.
  for (int n = 1; n < 1000; ++n) {
    std::string name(stem);
    if (n > 1) name.append("-").append(std::to_string(n));
    const fs::path target = dir / name.append(".json");
    if (::link(temporary.c_str(), target.c_str()) == 0) {
      fs::remove(temporary, ec);
      return target;
    }
    if (errno != EEXIST) {
      const std::string why = std::strerror(errno);
      fs::remove(temporary, ec);
      throw std::runtime_error(target.string() + ": cannot create: " + why);
    }
  }
  fs::remove(temporary, ec);
  throw std::runtime_error(dir.string() + ": 999 records named " + std::string(stem) + " exist");
}

}  // namespace shockbench::perf
