#include "sim/scenario/line_stretch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "sim/scenario/world.h"

namespace uavsim::sim {
namespace {

constexpr double kTowerReach_m = 1.0;   // a line's end within this of a tower's box hangs on it
constexpr double kSharedEnd_m = 0.5;    // tower-less supports: ends this close are one
constexpr double kJoinSearch_m = 60.0;  // how far from a tower a pass may meet the next one
constexpr double kOuterTie_m = 0.05;    // conductors this close across are equally far out

std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

// The supports and spans of one circuit.
struct Circuit {
  struct Support {
    std::string tower;  // empty: a shared end point
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  };
  struct Span {
    int a = 0, b = 0;  // supports, a < b
    std::vector<const PowerLine*> lines;
    std::vector<int> from_support;  // of each line's `from` end
  };
  std::vector<Support> supports;
  std::vector<Span> spans;

  std::string label(int support) const {
    const Support& s = supports[static_cast<std::size_t>(support)];
    return s.tower.empty() ? "the lines' end at " + fmt(s.p_W) : "tower '" + s.tower + "'";
  }
  int supportOf(const std::string& tower) const {
    for (std::size_t k = 0; k < supports.size(); ++k) {
      if (supports[k].tower == tower) return static_cast<int>(k);
    }
    return -1;
  }
  std::vector<std::vector<int>> neighbours() const {  // span indices per support
    std::vector<std::vector<int>> out(supports.size());
    for (std::size_t k = 0; k < spans.size(); ++k) {
      out[static_cast<std::size_t>(spans[k].a)].push_back(static_cast<int>(k));
      out[static_cast<std::size_t>(spans[k].b)].push_back(static_cast<int>(k));
    }
    return out;
  }
};

Circuit circuitOf(const World& world, const std::string& name,
                  const std::vector<std::pair<std::string, Eigen::AlignedBox3d>>& towers) {
  Circuit c;
  const auto support = [&](const Eigen::Vector3d& p_W) {
    // The tower whose box (horizontally, grown by kTowerReach_m) holds the end: the nearest.
    std::optional<std::size_t> best;
    double best_m = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < towers.size(); ++k) {
      const Eigen::AlignedBox3d& box = towers[k].second;
      const Eigen::Vector2d lo = box.min().head<2>().array() - kTowerReach_m;
      const Eigen::Vector2d hi = box.max().head<2>().array() + kTowerReach_m;
      if ((p_W.head<2>().array() < lo.array()).any() ||
          (p_W.head<2>().array() > hi.array()).any()) {
        continue;
      }
      const double d_m = (box.center().head<2>() - p_W.head<2>()).norm();
      if (d_m < best_m) best_m = d_m, best = k;
    }
    const std::string tower = best ? towers[*best].first : "";
    for (std::size_t k = 0; k < c.supports.size(); ++k) {
      const Circuit::Support& s = c.supports[k];
      if (best ? s.tower == tower : s.tower.empty() && (s.p_W - p_W).norm() <= kSharedEnd_m) {
        return static_cast<int>(k);
      }
    }
    c.supports.push_back({tower, best ? Eigen::Vector3d(towers[*best].second.center()) : p_W});
    return static_cast<int>(c.supports.size()) - 1;
  };
  std::map<std::pair<int, int>, std::size_t> span_of;
  for (const PowerLine& l : world.power_lines) {
    if (l.circuit != name) continue;
    const int a = support(l.from_W), b = support(l.to_W);
    if (a == b) continue;  // a jumper at one tower: nothing to fly beside
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    const auto [it, fresh] = span_of.emplace(key, c.spans.size());
    if (fresh) c.spans.push_back({key.first, key.second, {}, {}});
    c.spans[it->second].lines.push_back(&l);
    c.spans[it->second].from_support.push_back(a);
  }
  return c;
}

// The supports of the stretch in flight order, and the span between each two.
struct Path {
  std::vector<int> supports;
  std::vector<int> spans;
};

Path pathBetween(const Circuit& c, int from, int to) {
  const std::vector<std::vector<int>> adjacent = c.neighbours();
  std::vector<int> via(c.supports.size(), -1);  // the span a support was reached by
  std::vector<bool> seen(c.supports.size(), false);
  std::vector<int> queue{from};
  seen[static_cast<std::size_t>(from)] = true;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int s = queue[head];
    for (const int k : adjacent[static_cast<std::size_t>(s)]) {
      const int n = c.spans[static_cast<std::size_t>(k)].a == s
                        ? c.spans[static_cast<std::size_t>(k)].b
                        : c.spans[static_cast<std::size_t>(k)].a;
      if (seen[static_cast<std::size_t>(n)]) continue;
      seen[static_cast<std::size_t>(n)] = true;
      via[static_cast<std::size_t>(n)] = k;
      queue.push_back(n);
    }
  }
  Path p;
  if (!seen[static_cast<std::size_t>(to)]) return p;
  for (int s = to; s != from;) {
    const int k = via[static_cast<std::size_t>(s)];
    p.supports.push_back(s);
    p.spans.push_back(k);
    s = c.spans[static_cast<std::size_t>(k)].a == s ? c.spans[static_cast<std::size_t>(k)].b
                                                    : c.spans[static_cast<std::size_t>(k)].a;
  }
  p.supports.push_back(from);
  std::reverse(p.supports.begin(), p.supports.end());
  std::reverse(p.spans.begin(), p.spans.end());
  return p;
}

Eigen::Vector3d pointAt(const std::vector<Eigen::Vector3d>& poly, double f) {
  const double x = f * static_cast<double>(poly.size() - 1);
  const std::size_t i = std::min(poly.size() - 2, static_cast<std::size_t>(x));
  return poly[i] + (x - static_cast<double>(i)) * (poly[i + 1] - poly[i]);
}

// Where segments p0-p1 and q0-q1 cross horizontally: the fraction along p0-p1, if they do.
std::optional<std::pair<double, double>> crossing(const Eigen::Vector3d& p0,
                                                  const Eigen::Vector3d& p1,
                                                  const Eigen::Vector3d& q0,
                                                  const Eigen::Vector3d& q1) {
  const Eigen::Vector2d r = (p1 - p0).head<2>(), s = (q1 - q0).head<2>(), d = (q0 - p0).head<2>();
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const double t = (d.x() * s.y() - d.y() * s.x()) / denom;
  const double u = (d.x() * r.y() - d.y() * r.x()) / denom;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return std::make_pair(t, u);
}

// Joins the pass `next` to `prev` at a tower: where they cross (the inside of a turn), `prev`
// ends at the crossing and `next` goes on from it.
void joinAtTower(std::vector<Eigen::Vector3d>& prev, std::vector<Eigen::Vector3d>& next) {
  if (prev.size() < 2 || next.size() < 2) return;
  std::size_t i = prev.size() - 1;  // segments prev[i-1]-prev[i], searched back from the end
  for (double back_m = 0.0; i >= 1 && back_m <= kJoinSearch_m; --i) {
    double ahead_m = 0.0;
    for (std::size_t j = 0; j + 1 < next.size() && ahead_m <= kJoinSearch_m; ++j) {
      if (const auto x = crossing(prev[i - 1], prev[i], next[j], next[j + 1])) {
        const Eigen::Vector3d p_W = prev[i - 1] + x->first * (prev[i] - prev[i - 1]);
        prev.resize(i);
        prev.push_back(p_W);
        next.erase(next.begin(), next.begin() + static_cast<std::ptrdiff_t>(j + 1));
        return;
      }
      ahead_m += (next[j + 1] - next[j]).norm();
    }
    back_m += (prev[i] - prev[i - 1]).norm();
  }
}

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

std::vector<StretchSpan> lineStretch(const World& world, const StretchRequest& q) {
  std::vector<std::pair<std::string, Eigen::AlignedBox3d>> towers;
  for (const WorldObject& o : world.objects) {
    if (o.object_class == ObjectClass::kTower) towers.emplace_back(o.name, objectBox_W(o));
  }
  const bool towers_named = !q.from_tower.empty() || !q.to_tower.empty();
  if (towers_named && (q.from_tower.empty() || q.to_tower.empty())) {
    (q.from_tower.empty() ? q.to_key : q.from_key)
        .fail(
            "from_tower and to_tower go together: name both towers of the stretch, or "
            "neither to fly the whole circuit");
  }
  if (towers_named && q.from_tower == q.to_tower) {
    q.to_key.fail("from_tower and to_tower are both '" + q.from_tower +
                  "': a stretch needs two towers");
  }
  for (const auto& [key, tower] :
       {std::pair{&q.from_key, &q.from_tower}, {&q.to_key, &q.to_tower}}) {
    if (!towers_named) break;
    const std::string& name = *tower;  // clang 14 cannot capture a structured binding
    const bool exists =
        std::any_of(towers.begin(), towers.end(), [&](const auto& t) { return t.first == name; });
    if (!exists) {
      key->fail("world '" + world.name + "' (" + world.file +
                ") has no tower (an object of class " + "tower) named '" + *tower + "'");
    }
  }

  std::string name = q.circuit;
  Circuit c;
  if (name.empty()) {
    // The circuit passing both towers.
    std::set<std::string> names;
    for (const PowerLine& l : world.power_lines) {
      if (!l.circuit.empty()) names.insert(l.circuit);
    }
    std::vector<std::string> passing;
    for (const std::string& n : names) {
      Circuit candidate = circuitOf(world, n, towers);
      if (candidate.supportOf(q.from_tower) >= 0 && candidate.supportOf(q.to_tower) >= 0) {
        passing.push_back(n);
        c = std::move(candidate);
      }
    }
    if (passing.size() != 1) {
      std::string list;
      for (const std::string& n : passing) list += (list.empty() ? "" : ", ") + n;
      q.from_key.fail(passing.empty()
                          ? "no circuit of world '" + world.name + "' has spans at both '" +
                                q.from_tower + "' and '" + q.to_tower + "'"
                          : "several circuits pass '" + q.from_tower + "' and '" + q.to_tower +
                                "' (" + list + "): name one with mission.circuit");
    }
    name = passing.front();
  } else {
    c = circuitOf(world, name, towers);
    if (c.spans.empty()) {
      q.circuit_key.fail("world '" + world.name + "' (" + world.file +
                         ") has no power line of circuit '" + name + "' between two supports");
    }
  }

  int from = -1, to = -1;
  if (towers_named) {
    from = c.supportOf(q.from_tower);
    to = c.supportOf(q.to_tower);
    if (from < 0)
      q.from_key.fail("tower '" + q.from_tower + "' holds no span of circuit '" + name + "'");
    if (to < 0) q.to_key.fail("tower '" + q.to_tower + "' holds no span of circuit '" + name + "'");
  } else {
    // One chain: two ends, no support with more than two spans, all of it connected.
    const std::vector<std::vector<int>> adjacent = c.neighbours();
    std::vector<int> ends;
    for (std::size_t s = 0; s < adjacent.size(); ++s) {
      if (adjacent[s].size() > 2) {
        q.circuit_key.fail("circuit '" + name + "' branches at " + c.label(static_cast<int>(s)) +
                           " (" + std::to_string(adjacent[s].size()) +
                           " spans meet there): name the stretch with from_tower and to_tower");
      }
      if (adjacent[s].size() == 1) ends.push_back(static_cast<int>(s));
    }
    if (ends.size() != 2 || c.spans.size() + 1 != c.supports.size()) {
      q.circuit_key.fail("circuit '" + name + "' is not one chain of spans (" +
                         std::to_string(ends.size()) + " ends, " + std::to_string(c.spans.size()) +
                         " spans on " + std::to_string(c.supports.size()) +
                         " supports): name the stretch with from_tower and to_tower");
    }
    const auto distance = [&](int s) {
      return (c.supports[static_cast<std::size_t>(s)].p_W - q.start_W).head<2>().norm();
    };
    from = distance(ends[0]) <= distance(ends[1]) ? ends[0] : ends[1];
    to = from == ends[0] ? ends[1] : ends[0];
  }
  const Path path = pathBetween(c, from, to);
  if (path.spans.empty()) {
    q.to_key.fail("circuit '" + name + "' has no chain of spans from " + c.label(from) + " to " +
                  c.label(to));
  }

  // The side: that of the first span facing the start, kept left or right of the flight.
  std::vector<StretchSpan> out;
  double side = 0.0;
  for (std::size_t k = 0; k < path.spans.size(); ++k) {
    const Circuit::Span& span = c.spans[static_cast<std::size_t>(path.spans[k])];
    const int a = path.supports[k];
    const PowerLine& first = *span.lines.front();
    const bool first_forward = span.from_support.front() == a;
    Eigen::Vector3d along_W = first_forward ? first.to_W - first.from_W : first.from_W - first.to_W;
    along_W.z() = 0.0;
    along_W.normalize();
    const Eigen::Vector3d left_W = Eigen::Vector3d::UnitZ().cross(along_W);
    if (k == 0) {
      const Eigen::Vector3d a_W = first_forward ? first.from_W : first.to_W;
      side = (q.start_W - a_W).dot(left_W) >= 0.0 ? 1.0 : -1.0;
    }
    const Eigen::Vector3d across_W = side * left_W;
    StretchSpan s;
    s.from_tower = c.supports[static_cast<std::size_t>(a)].tower;
    s.to_tower = c.supports[static_cast<std::size_t>(path.supports[k + 1])].tower;
    const double span_m = (first.to_W - first.from_W).norm();
    const int stations = std::max(2, static_cast<int>(std::ceil(span_m)) + 1);
    for (int i = 0; i < stations; ++i) {
      const double f = static_cast<double>(i) / (stations - 1);
      // The outermost conductor; of phases hung equally far out (the levels of one side of a
      // double-circuit tower), the highest, so that the pass does not jump between levels.
      std::optional<Eigen::Vector3d> outer_W;
      for (std::size_t n = 0; n < span.lines.size(); ++n) {
        const PowerLine* l = span.lines[n];
        const double g = span.from_support[n] == a ? f : 1.0 - f;
        for (const std::vector<Eigen::Vector3d>& conductor : l->conductor_points_W) {
          if (conductor.size() < 2) continue;
          const Eigen::Vector3d p_W = pointAt(conductor, g);
          const double out_m = outer_W ? p_W.dot(across_W) - outer_W->dot(across_W) : 1.0;
          if (out_m > kOuterTie_m || (out_m >= -kOuterTie_m && p_W.z() > outer_W->z()))
            outer_W = p_W;
        }
      }
      if (!outer_W) break;
      s.pass_W.push_back(*outer_W + q.standoff_m * across_W +
                         q.height_offset_m * Eigen::Vector3d::UnitZ());
    }
    for (const PowerLine* l : span.lines) s.lines.push_back(l->name);
    if (!out.empty()) joinAtTower(out.back().pass_W, s.pass_W);
    out.push_back(std::move(s));
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].length_m = polylineLength(out[k].pass_W);
    if (k > 0 && !out[k].pass_W.empty() && !out[k - 1].pass_W.empty()) {
      out[k].length_m += (out[k].pass_W.front() - out[k - 1].pass_W.back()).norm();
    }
  }
  return out;
}

}  // namespace uavsim::sim
