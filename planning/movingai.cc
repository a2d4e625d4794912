#include "planning/movingai.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace uavsim::planning {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(path + ":0: error: cannot open the file for reading (" +
                             std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ":0: error: failed while reading the file");
  return text.str();
}

// Splits text into lines, numbering from 1, and each line into whitespace-separated fields.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  // The next non-blank line's fields; false at the end of the text.
  bool next(std::vector<std::string_view>* fields) {
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      fields->clear();
      size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
        if (j > i) fields->push_back(line.substr(i, j - i));
        i = j;
      }
      if (!fields->empty()) return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw MovingAiParseError(file_, line_, message);
  }

  int toInt(std::string_view field, const char* what) const {
    int value = 0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec != std::errc() || ptr != field.data() + field.size()) {
      fail(std::string("expected an integer ") + what + ", got '" + std::string(field) + "'");
    }
    return value;
  }

  double toDouble(std::string_view field, const char* what) const {
    double value = 0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(value)) {
      fail(std::string("expected a number ") + what + ", got '" + std::string(field) + "'");
    }
    return value;
  }

  int line() const { return line_; }

 private:
  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 0;
};

std::string fieldCount(size_t n) { return std::to_string(n) + (n == 1 ? " field" : " fields"); }

}  // namespace

MovingAiParseError::MovingAiParseError(const std::string& file, int line,
                                       const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": error: " + message),
      file_(file),
      line_(line),
      message_(message) {}

OccupancyGrid parseMovingAiMap(std::string_view text, const std::string& file_name) {
  LineReader reader(text, file_name);
  std::vector<std::string_view> f;
  if (!reader.next(&f)) {
    throw MovingAiParseError(file_name, 0, "empty map: expected a first line 'voxel X Y Z'");
  }
  if (f.size() != 4 || f[0] != "voxel") {
    reader.fail("expected the header 'voxel X Y Z' (three cell counts)");
  }
  Eigen::Vector3i size;
  for (int a = 0; a < 3; ++a) {
    size[a] = reader.toInt(f[a + 1], "cell count in the header");
    if (size[a] < 1) reader.fail("cell counts in the header must be at least 1");
  }
  if (int64_t{size.x()} * size.y() * size.z() > std::numeric_limits<int32_t>::max()) {
    reader.fail("map too large: at most 2^31 - 1 cells");
  }
  OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 1.0, size));
  while (reader.next(&f)) {
    if (f.size() != 3) {
      reader.fail("expected a blocked voxel 'x y z', got " + fieldCount(f.size()));
    }
    Eigen::Vector3i cell;
    for (int a = 0; a < 3; ++a) cell[a] = reader.toInt(f[a], "voxel coordinate");
    if (!grid.contains(cell)) {
      std::ostringstream msg;
      msg << "voxel " << cell.transpose() << " is outside the map of " << size.transpose()
          << " voxels declared in the header (valid coordinates are 0 .. size - 1)";
      reader.fail(msg.str());
    }
    grid.setOccupied(cell);
  }
  return grid;
}

OccupancyGrid loadMovingAiMap(const std::string& path) {
  return parseMovingAiMap(readFile(path), path);
}

MovingAiScenario parseMovingAiScenario(std::string_view text, const std::string& file_name) {
  LineReader reader(text, file_name);
  std::vector<std::string_view> f;
  if (!reader.next(&f)) {
    throw MovingAiParseError(file_name, 0, "empty scenario: expected a first line 'version 1'");
  }
  if (f.size() != 2 || f[0] != "version") reader.fail("expected the header 'version 1'");
  if (f[1] != "1" && f[1] != "1.0") {
    reader.fail("unsupported scenario version '" + std::string(f[1]) + "': expected 'version 1'");
  }
  MovingAiScenario scenario;
  if (!reader.next(&f)) {
    throw MovingAiParseError(file_name, reader.line(),
                             "expected the map's file name after 'version 1'");
  }
  if (f.size() != 1) reader.fail("expected the map's file name alone on the second line");
  scenario.map_name = std::string(f[0]);
  while (reader.next(&f)) {
    if (f.size() != 8) {
      reader.fail(
          "expected a problem 'sx sy sz gx gy gz optimal_cost heuristic_ratio' (8 "
          "fields), got " +
          fieldCount(f.size()));
    }
    MovingAiProblem p;
    for (int a = 0; a < 3; ++a) {
      p.start[a] = reader.toInt(f[a], "start coordinate");
      p.goal[a] = reader.toInt(f[a + 3], "goal coordinate");
    }
    if ((p.start.array() < 0).any() || (p.goal.array() < 0).any()) {
      reader.fail("start and goal coordinates must be >= 0");
    }
    p.optimal_cost = reader.toDouble(f[6], "optimal cost");
    p.heuristic_ratio = reader.toDouble(f[7], "heuristic ratio");
    if (p.optimal_cost < 0) reader.fail("the optimal cost must be >= 0");
    p.line = reader.line();
    scenario.problems.push_back(p);
  }
  return scenario;
}

MovingAiScenario loadMovingAiScenario(const std::string& path) {
  return parseMovingAiScenario(readFile(path), path);
}

}  // namespace uavsim::planning
