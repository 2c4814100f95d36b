// The sweep table: one row a point, built from the point files so that a run
// and a merge of shard outputs produce the same bytes.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "base/atomic_file.h"
#include "experiments/sweep_runner.h"

namespace tpfit {
namespace {

struct Row {
  std::size_t index = 0;
  std::string hash, dataset, status, message;
  std::vector<std::pair<std::string, std::string>> cells;   // axes, metrics, labels
  std::vector<std::pair<std::string, std::string>> timings;
};

std::string NumberText(const YAML::Node& node) {
  if (node.IsNull()) return "nan";
  double v = 0;
  if (!YAML::convert<double>::decode(node, v)) return node.Scalar();
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

Status ReadRow(const std::string& path, Row* row) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Status::InvalidInput(path + ": not a readable point file: " + e.what());
  }
  if (!n["schema"] || n["schema"].Scalar() != "tpfit.sweep.point") {
    return Status::InvalidInput(path + ": not a tpfit sweep point file");
  }
  row->index = n["index"].as<std::size_t>();
  row->hash = n["hash"].Scalar();
  row->dataset = n["dataset"].Scalar();
  row->status = n["status"].Scalar();
  row->message = n["message"].Scalar();
  for (const auto& kv : n["axes"]) row->cells.push_back({kv.first.Scalar(), kv.second.Scalar()});
  for (const auto& kv : n["metrics"]) {
    row->cells.push_back({kv.first.Scalar(), NumberText(kv.second)});
  }
  for (const auto& kv : n["labels"]) row->cells.push_back({kv.first.Scalar(), kv.second.Scalar()});
  for (const auto& kv : n["timings_s"]) {
    row->timings.push_back({kv.first.Scalar(), NumberText(kv.second)});
  }
  return Status::Ok();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Column order: first appearance over the rows in index order.
std::vector<std::string> Columns(const std::vector<Row>& rows, bool timings) {
  std::vector<std::string> cols;
  for (const Row& r : rows) {
    for (const auto& [k, v] : timings ? r.timings : r.cells) {
      if (std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
    }
  }
  return cols;
}

std::string Cell(const std::vector<std::pair<std::string, std::string>>& cells,
                 const std::string& key) {
  for (const auto& [k, v] : cells) {
    if (k == key) return v;
  }
  return "";
}

}  // namespace

Status WriteSweepTables(const std::vector<std::string>& point_dirs, const std::string& out_dir,
                        std::size_t* num_rows, const std::set<std::string>* only_hashes) {
  std::map<std::string, Row> by_hash;
  for (const std::string& dir : point_dirs) {
    const std::filesystem::path points = std::filesystem::path(dir) / "points";
    std::error_code ec;
    if (!std::filesystem::is_directory(points, ec)) {
      return Status::IoError(dir + ": no points/ folder (not a sweep output)");
    }
    for (const auto& entry : std::filesystem::directory_iterator(points)) {
      if (entry.path().extension() != ".json") continue;
      Row row;
      if (only_hashes != nullptr && only_hashes->count(entry.path().stem().string()) == 0) {
        continue;
      }
      if (Status s = ReadRow(entry.path().string(), &row); !s.ok()) return s;
      by_hash[row.hash] = row;
    }
  }
  std::vector<Row> rows;
  for (auto& [h, r] : by_hash) rows.push_back(std::move(r));
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.index < b.index; });
  const std::vector<std::string> cols = Columns(rows, false);
  const std::vector<std::string> tcols = Columns(rows, true);

  std::ostringstream csv, md, timing;
  csv << "index,hash,dataset,status";
  md << "| index | dataset | status";
  for (const std::string& c : cols) {
    csv << "," << CsvField(c);
    md << " | " << c;
  }
  csv << ",message\n";
  md << " |\n|---|---|---";
  for (std::size_t i = 0; i < cols.size(); ++i) md << "|---";
  md << "|\n";
  timing << "index,hash";
  for (const std::string& c : tcols) timing << "," << CsvField(c);
  timing << "\n";
  for (const Row& r : rows) {
    csv << r.index << "," << r.hash << "," << CsvField(r.dataset) << "," << r.status;
    md << "| " << r.index << " | " << r.dataset << " | " << r.status;
    for (const std::string& c : cols) {
      const std::string v = Cell(r.cells, c);
      csv << "," << CsvField(v);
      md << " | " << v;
    }
    csv << "," << CsvField(r.message) << "\n";
    md << " |\n";
    timing << r.index << "," << r.hash;
    for (const std::string& c : tcols) timing << "," << Cell(r.timings, c);
    timing << "\n";
  }
  if (Status s = MakeDirectories(out_dir); !s.ok()) return s;
  if (Status s = WriteFileAtomically(out_dir + "/table.csv", csv.str()); !s.ok()) return s;
  if (Status s = WriteFileAtomically(out_dir + "/table.md", md.str()); !s.ok()) return s;
  if (Status s = WriteFileAtomically(out_dir + "/timing.csv", timing.str()); !s.ok()) return s;
  *num_rows = rows.size();
  return Status::Ok();
}

}  // namespace tpfit
