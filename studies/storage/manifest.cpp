#include "usvtrack/studies/storage/manifest.hpp"


namespace usv {

StudyManifestWriter::StudyManifestWriter(const std::string& path, const StudyManifest& manifest)
    : file_(path), json_(file_.stream()) {
  json_.begin_object();
  json_.key("kind").value(manifest.kind);
  json_.key("config").value(manifest.config);
  json_.key("overrides").begin_array();
  for (const auto& o : manifest.overrides) json_.value(o);
  json_.end_array();
  json_.key("grid_keys").begin_array();
  for (const auto& k : manifest.grid_keys) json_.value(k);
  json_.end_array();
  json_.key("runs").begin_array();
}

void StudyManifestWriter::add_run(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) {
  json_.begin_object();
  json_.key("index").value(static_cast<long>(index));
  json_.key("label").value(spec.label);
  json_.key("dir").value(spec.subdir);
  json_.key("controller").value(result.controller);
  json_.key("status").value(to_string(result.status));
  if (!result.reason.empty()) json_.key("reason").value(result.reason);
  json_.key("parameters").begin_object();
  for (const auto& [k, v] : spec.parameters) json_.key(k).value(v);
  json_.end_object();
  if (result.metrics.predefined_time) json_.key("predefined_time").value(*result.metrics.predefined_time);
  json_.end_object();
}

void StudyManifestWriter::commit() {
  json_.end_array();
  json_.end_object();
  file_.stream() << "\n";
  file_.commit();
}

}  // namespace usv
