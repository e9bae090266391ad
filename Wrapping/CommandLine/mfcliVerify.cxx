// metricfields verify: whether a run folder still holds the one run its manifest.json describes
// (mfcliRunFolder.h): every listed file present with its size and BLAKE2b-256, no file the run did
// not write, and the provenance stamps (mfcliProvenance.h) of the derived files naming the mesh
// beside them. Read-only: it takes no lock, but reports a folder that a command is writing now.
#include "mfcli.h"
#include "mfcliProvenance.h"
#include "mfcliRunFolder.h"

#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfHash.h"
#include "mfInputFile.h"

#include "vtkDataObject.h"
#include "vtkUnstructuredGrid.h"
#include "vtk_jsoncpp.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

struct Report
{
  std::vector<std::string> problems; ///< one short phrase each, for the failure message

  void line(const std::string& name, const std::string& verdict)
  {
    std::ostringstream s;
    s << "  " << std::left << std::setw(20) << name << " " << verdict;
    mfcli::info(s.str());
  }
  void problem(const std::string& name, const std::string& verdict)
  {
    this->line(name, verdict);
    this->problems.push_back(name + " " + verdict.substr(0, verdict.find(" (")));
  }
};

Json::Value readManifest(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw mfcli::Failure("'" + path +
                         "' is missing: no run was committed into this folder (or its " +
                         "commit was cut short); rerun it");
  }
  Json::CharReaderBuilder builder;
  Json::Value root;
  std::string errors;
  if (!Json::parseFromStream(builder, in, &root, &errors) || !root.isObject()) {
    throw mfcli::Failure("'" + path +
                         "' is not a valid manifest (JSON: " + mf::printable(errors, 200) + ")");
  }
  if (root["format"].asString() != "metricfields run folder 1" || !root["files"].isArray()) {
    throw mfcli::Failure("'" + path + "' is not a metricfields run manifest (no \"format\": " +
                         "\"metricfields run folder 1\" with a \"files\" list)");
  }
  return root;
}

// A listed name must be a plain file name of the folder: a manifest naming "../x" is refused.
bool plainName(const std::string& name)
{
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos;
}

// Size and hash of each listed file against the manifest; returns the names that match.
std::set<std::string> checkFiles(const std::string& folder, const Json::Value& files, Report& r)
{
  std::set<std::string> ok;
  for (const Json::Value& entry : files) {
    const std::string name = entry["name"].asString();
    if (!plainName(name) || !entry["bytes"].isIntegral() || !entry["blake2b-256"].isString()) {
      r.problem(name.empty() ? "(unnamed)" : name, "invalid entry in manifest.json");
      continue;
    }
    const std::string path = folder + "/" + name;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      r.problem(name, "missing");
      continue;
    }
    const long long bytes = static_cast<long long>(fs::file_size(path, ec));
    const long long listed = entry["bytes"].asInt64();
    std::string hash;
    try {
      hash = mf::hashFile(path);
    } catch (const mf::InputError& e) {
      r.problem(name, std::string("unreadable (") + e.what() + ")");
      continue;
    }
    if (bytes != listed) {
      r.problem(name,
                "modified (" + std::to_string(bytes) + " bytes, manifest.json lists " +
                  std::to_string(listed) + ")");
    } else if (hash != entry["blake2b-256"].asString()) {
      r.problem(name, "modified (same size, another BLAKE2b-256)");
    } else {
      r.line(name, "OK");
      ok.insert(name);
    }
  }
  return ok;
}

// Files of the folder that the manifest does not list (a run's own lock and manifest aside).
void checkExtra(const std::string& folder, const Json::Value& files, Report& r)
{
  std::set<std::string> listed = {mfcli::RunFolder::kManifest, mfcli::RunFolder::kLock};
  for (const Json::Value& entry : files) {
    listed.insert(entry["name"].asString());
  }
  std::vector<std::string> extra;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (!listed.count(name)) {
      extra.push_back(name);
    }
  }
  std::sort(extra.begin(), extra.end());
  for (const std::string& name : extra) {
    r.problem(mf::printable(name, 200),
              mf::isTemporaryName(name) ? "extra (a temporary of an unfinished write)"
                                        : "extra (not in manifest.json)");
  }
}

std::string shortHash(const std::string& hex)
{
  return hex.substr(0, 12);
}

// mesh.vtu against the manifest's mesh stamp, and each derived file's stamp against mesh.vtu.
void checkProvenance(const std::string& folder, const Json::Value& manifest, Report& r)
{
  const std::string meshPath = folder + "/mesh.vtu";
  std::error_code ec;
  if (!fs::is_regular_file(meshPath, ec)) {
    return; // reported missing above, or not listed: nothing to compare with
  }
  mfcli::MeshStamp mesh;
  try {
    mesh = mfcli::stampOf(mfcli::readMesh(meshPath));
  } catch (const std::exception& e) {
    r.problem("mesh.vtu", "unreadable (" + mf::printable(e.what(), 300) + ")");
    return;
  }
  const Json::Value& listed = manifest["mesh"];
  if (listed["geometry"].asString() != mesh.geometry ||
      listed["metric"].asString() != mesh.metric) {
    r.problem("mesh.vtu",
              "provenance: not the mesh manifest.json names (mesh hash " +
                shortHash(mesh.geometry) + ", manifest " +
                shortHash(listed["geometry"].asString()) + ")");
  }
  std::vector<std::string> same;
  for (const std::string& name : mfcli::RunFolder::outputNames()) {
    if (name == "mesh.vtu" || name == mfcli::RunFolder::kManifest) {
      continue; // the reference itself, and the one file without a stamp
    }
    const std::string path = folder + "/" + name;
    if (!fs::is_regular_file(path, ec)) {
      continue;
    }
    mfcli::MeshStamp from;
    try {
      from = mfcli::stampIn(mfcli::readXML(path));
    } catch (const std::exception& e) {
      r.problem(name, "unreadable (" + mf::printable(e.what(), 300) + ")");
      continue;
    }
    if (from.empty()) {
      r.problem(name, "provenance: no SourceMeshGeometry stamp (not written by `run`)");
    } else if (from.geometry != mesh.geometry) {
      r.problem(name,
                "provenance: computed from another mesh than mesh.vtu (mesh hash " +
                  shortHash(from.geometry) + " vs " + shortHash(mesh.geometry) + ")");
    } else if (from.metric != mesh.metric) {
      r.problem(name,
                "provenance: computed with another MetricSqrt than mesh.vtu's (metric hash " +
                  shortHash(from.metric) + " vs " + shortHash(mesh.metric) + ")");
    } else {
      same.push_back(name);
    }
  }
  if (!same.empty()) {
    std::string names;
    for (const std::string& n : same) {
      names += (names.empty() ? "" : ", ") + n;
    }
    r.line("provenance",
           names + " computed from mesh.vtu (mesh hash " + shortHash(mesh.geometry) + ")");
  }
}

std::string runVerify(const mfcli::Arguments& args)
{
  args.expectPositional(1, "a run folder (the -o of `metricfields run`)");
  const std::string folder = args.positional[0];
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw mfcli::Failure("'" + folder + "' is not a folder (verify takes the -o of `run`)");
  }
  std::string pid;
  if (mfcli::FolderLock::isHeld(folder, pid)) {
    throw mfcli::Failure("'" + folder + "' is being written by pid " + pid +
                         " now; verify it when that command is done");
  }
  const Json::Value manifest = readManifest(folder + "/" + mfcli::RunFolder::kManifest);
  mfcli::info("verify " + folder + " (" + manifest["program"].asString() + "):");
  Report report;
  const std::set<std::string> ok = checkFiles(folder, manifest["files"], report);
  checkExtra(folder, manifest["files"], report);
  checkProvenance(folder, manifest, report);
  if (!report.problems.empty()) {
    std::string list;
    for (const std::string& p : report.problems) {
      list += (list.empty() ? "" : "; ") + p;
    }
    throw mfcli::Failure("'" + folder +
                         "' does not hold the run its manifest.json describes: " + list);
  }
  return "verify: '" + folder + "' holds one consistent run: " + std::to_string(ok.size()) +
         " files as manifest.json lists them, provenance stamps agree";
}

mfcli::Registrar registrar(
  {"verify",
   "check a run folder against its manifest.json (hashes, extra files, provenance stamps)",
   "  metricfields verify OUTDIR\n"
   "  (exit 0 if every file is as the run wrote it, 1 if any is modified, missing or extra)",
   {},
   runVerify});
} // namespace
