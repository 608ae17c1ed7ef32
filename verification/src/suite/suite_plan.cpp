#include <algorithm>
#include <map>
#include <set>

#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/config/text_hash.hpp>
#include <shockbench/verification/run/case_run.hpp>
#include <shockbench/verification/suite/suite_plan.hpp>

namespace shockbench::verification {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The low 32 bits of FNV-1a over the items, each followed by '|'.
std::string short_hash(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& s : items) text += s + "|";
  return fnv1a_hex(text).substr(8);
}

std::vector<int> case_dimensions(const CaseLibrary& library, const std::string& name) {
  ParameterSet p = library.case_parameters(name);
  std::vector<int> dims;
  for (double d : p.numbers("Case", "dims", Range::closed(1, 3))) dims.push_back(int(d));
  return dims;
}

// "sod" or "sod:3" (also "sod:3d") -> the case and its dimensions.
std::pair<std::string, std::vector<int>> parse_case_item(const CaseLibrary& library,
                                                         const std::string& item) {
  const auto colon = item.find(':');
  const std::string name = item.substr(0, colon);
  library.case_parameters(name);  // throws naming the known cases
  const std::vector<int> dims = case_dimensions(library, name);
  if (colon == std::string::npos) return {name, dims};
  std::string d = item.substr(colon + 1);
  if (!d.empty() && (d.back() == 'd' || d.back() == 'D')) d.pop_back();
  const int dim = (d.size() == 1 && d[0] >= '1' && d[0] <= '3') ? d[0] - '0' : 0;
  if (std::find(dims.begin(), dims.end(), dim) == dims.end()) {
    std::string allowed;
    for (int k : dims) allowed += (allowed.empty() ? "" : ", ") + std::to_string(k);
    throw ParameterError("--cases: '" + item + "': case " + name + " runs in " + allowed
                         + " dimensions");
  }
  return {name, {dim}};
}

}  // namespace

SuiteKind parse_suite_kind(const std::string& text) {
  if (text == "quick") return SuiteKind::quick;
  if (text == "full") return SuiteKind::full;
  throw ParameterError("--suite: '" + text + "' is unknown (allowed: quick, full)");
}

const char* to_string(SuiteKind kind) {
  return kind == SuiteKind::quick ? "quick" : "full";
}

std::string suite_folder_name(const CaseRequest& request) {
  std::string name =
      run_folder_name(request.case_name, request.dim, request.variant, request.resolution);
  if (!request.overrides.empty()) name += "-set" + short_hash(request.overrides);
  return name;
}

SuitePlan plan_suite(const CaseLibrary& library, const SuiteSelection& selection,
                     const std::vector<Gate>& all_gates) {
  // Cases and dimensions, in the order given (or the library's).
  std::vector<std::pair<std::string, std::vector<int>>> cases;
  if (selection.cases.empty()) {
    for (const auto& name : library.case_names()) {
      cases.emplace_back(name, case_dimensions(library, name));
    }
  } else {
    for (const auto& item : selection.cases) cases.push_back(parse_case_item(library, item));
  }
  std::vector<std::string> variants = selection.variants;
  if (variants.empty()) {
    variants = selection.kind == SuiteKind::quick ? std::vector<std::string>{"standard"}
                                                  : library.variant_names();
  }
  const auto known = library.variant_names();
  for (const auto& v : variants) {
    if (std::find(known.begin(), known.end(), v) == known.end()) {
      throw ParameterError("--variants: variant '" + v + "' is unknown (allowed: " + join(known)
                           + ")");
    }
  }

  SuitePlan plan;
  std::set<std::string> seen;
  // A gate's run without overrides is one more rung of its case's ladder.
  auto add = [&](CaseRequest r, bool on_ladder) {
    r.dim = resolve_dimension(library, r);
    on_ladder = on_ladder || r.overrides.empty();
    const std::string folder = suite_folder_name(r);
    if (seen.insert(folder).second) {
      plan.runs.push_back({r, folder, on_ladder});
    } else if (on_ladder) {
      for (auto& run : plan.runs) {
        if (run.folder == folder) run.on_ladder = true;
      }
    }
  };
  const std::string ladder_kind = selection.kind == SuiteKind::quick ? "quick" : "ladder";
  for (const auto& [name, dims] : cases) {
    for (int dim : dims) {
      const auto ladder = resolution_ladder(library, name, dim, ladder_kind);
      for (const auto& variant : variants) {
        for (double resolution : ladder) add({name, dim, resolution, variant, {}}, true);
      }
    }
  }

  // The gates of the selection, and their runs.
  // With no variants named, every gate of the selected cases belongs (the quick suite judges
  // what CI judges, rsph gates included); with --variants, only theirs.
  const bool any_variant = selection.variants.empty();
  auto selected = [&](const std::string& name, int dim, const std::string& variant) {
    if (!any_variant && std::find(variants.begin(), variants.end(), variant) == variants.end()) {
      return false;
    }
    for (const auto& [c, dims] : cases) {
      if (c == name && std::find(dims.begin(), dims.end(), dim) != dims.end()) return true;
    }
    return false;
  };
  for (const Gate& g : all_gates) {
    if (g.slow && selection.kind == SuiteKind::quick) continue;
    if (!selected(g.case_name, g.dim, g.variant)) continue;
    plan.gates.push_back(g);
    for (double r : g.resolutions) add({g.case_name, g.dim, r, g.variant, g.overrides}, false);
    if (g.quantity == "norm_ratio" || g.quantity == "metric_ratio") {
      add({g.case_name, g.ratio_dim, g.ratio_resolution, g.variant, g.overrides}, false);
    }
  }
  // Coarse to fine within each case, dimension and variant; cases keep their order.
  std::map<std::string, std::size_t> group_order;
  for (const auto& run : plan.runs) {
    const std::string key =
        run.request.case_name + "/" + std::to_string(run.request.dim) + "/" + run.request.variant;
    group_order.emplace(key, group_order.size());
  }
  std::stable_sort(plan.runs.begin(), plan.runs.end(),
                   [&](const PlannedRun& a, const PlannedRun& b) {
                     auto key = [](const PlannedRun& r) {
                       return r.request.case_name + "/" + std::to_string(r.request.dim) + "/"
                              + r.request.variant;
                     };
                     const auto ga = group_order.at(key(a)), gb = group_order.at(key(b));
                     if (ga != gb) return ga < gb;
                     return a.request.resolution < b.request.resolution;
                   });
  return plan;
}

namespace {
template <int Dim>
RunPreview preview_in(const CaseLibrary& library, const CaseRequest& request) {
  const PreparedCase<Dim> prepared = prepare_case<Dim>(library, request);
  return {prepared.parameters.hash(), prepared.initial.particles.size(),
          prepared.settings.end_time};
}
}  // namespace

RunPreview preview_run(const CaseLibrary& library, const CaseRequest& request) {
  const int dim = resolve_dimension(library, request);
  if (dim == 1) return preview_in<1>(library, request);
  if (dim == 2) return preview_in<2>(library, request);
  return preview_in<3>(library, request);
}

std::string configuration_hash(const CaseLibrary& library, const CaseRequest& request) {
  return preview_run(library, request).configuration_hash;
}

void estimate_costs(const CaseLibrary& library, SuitePlan& plan) {
  for (auto& run : plan.runs) {
    const RunPreview p = preview_run(library, run.request);
    run.cost = double(p.particles) * run.request.resolution * p.end_time;
  }
}

}  // namespace shockbench::verification
