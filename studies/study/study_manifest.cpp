#include "studies/study/study_manifest.hpp"

#include <cctype>
#include <sstream>

#include "studies/json_writer.hpp"

namespace usv {

std::string display_name(const std::string& controller) {
  std::string rest = controller, prefix;
  const std::string adaptive = "adaptive-";
  if (rest.rfind(adaptive, 0) == 0) {
    prefix = "Adaptive ";
    rest = rest.substr(adaptive.size());
  }
  for (auto& c : rest) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return prefix + rest;
}

std::string study_json(const StudyManifest& manifest, const std::vector<StudyRunSpec>& runs,
                       const std::vector<StudyRunResult>& results) {
  std::ostringstream out;
  JsonWriter j(out);
  j.begin_object();
  j.key("kind").value(manifest.kind);
  j.key("config").value(manifest.config);
  j.key("overrides").begin_array();
  for (const auto& o : manifest.overrides) j.value(o);
  j.end_array();
  j.key("grid_keys").begin_array();
  for (const auto& k : manifest.grid_keys) j.value(k);
  j.end_array();
  j.key("runs").begin_array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    j.begin_object();
    j.key("index").value(static_cast<long>(i));
    j.key("label").value(runs[i].label);
    j.key("dir").value(runs[i].subdir);
    j.key("controller").value(results[i].controller);
    j.key("status").value(results[i].status);
    if (!results[i].reason.empty()) j.key("reason").value(results[i].reason);
    j.key("parameters").begin_object();
    for (const auto& [k, v] : runs[i].parameters) j.key(k).value(v);
    j.end_object();
    if (results[i].metrics.predefined_time) j.key("predefined_time").value(*results[i].metrics.predefined_time);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  out << "\n";
  return out.str();
}

}  // namespace usv
