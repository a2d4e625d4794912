#include "sim/batch_report.h"

#include <cstdio>

#include "sim/report_html.h"

namespace uavsim::sim {
namespace {

std::string number(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "&ndash;";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v.get<double>());
  return buffer;
}

}  // namespace

std::string batchReportHtml(const nlohmann::ordered_json& s) {
  const std::string name = htmlEscape(s.at("scenario").get<std::string>());
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Batch " + name +
      "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
      "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}th{background:#eee}"
      "td.l,th.l{text-align:left}code{background:#f4f4f4}</style></head><body>\n";
  h += "<h1>Batch: " + name + "</h1>\n<p>" + number(s.at("runs")) + " runs (base seed " +
       number(s.at("seed")) + ", shard " + number(s.at("shard")[0]) + "/" +
       number(s.at("shard")[1]) + "), " + number(s.at("successes")) + " successes.</p>\n";
  if (!s.at("success_rate").is_null()) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "<p><b>Success rate %.1f%%</b> (95%% Wilson interval %.1f%% to %.1f%%)</p>\n",
                  100.0 * s.at("success_rate").get<double>(),
                  100.0 * s.at("success_rate_ci95")[0].get<double>(),
                  100.0 * s.at("success_rate_ci95")[1].get<double>());
    h += line;
  }
  h += "<h2>Failures by reason</h2>\n<table><tr><th class=\"l\">reason</th><th>runs</th></tr>\n";
  for (const auto& [reason, count] : s.at("failures").items()) {
    h += "<tr><td class=\"l\">" + htmlEscape(reason) + "</td><td>" + number(count) + "</td></tr>\n";
  }
  h += "</table>\n<h2>Metrics</h2>\n<table><tr><th class=\"l\">metric</th><th>runs</th>"
       "<th>mean</th><th>std</th><th>min</th><th>p50</th><th>p95</th><th>max</th></tr>\n";
  for (const auto& [metric, st] : s.at("metrics").items()) {
    h += "<tr><td class=\"l\">" + htmlEscape(metric) + "</td>";
    if (st.is_null()) {
      h += "<td colspan=\"7\" class=\"l\">no run reports it</td></tr>\n";
      continue;
    }
    for (const char* k : {"count", "mean", "std", "min", "p50", "p95", "max"}) {
      h += "<td>" + number(st.at(k)) + "</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n<h2>Failed runs</h2>\n";
  if (s.at("failed_runs").empty()) {
    h += "<p>None.</p>\n";
  } else {
    h += "<table><tr><th>run</th><th>seed</th><th class=\"l\">failure</th><th "
         "class=\"l\">detail</th><th class=\"l\">replay</th></tr>\n";
    for (const auto& f : s.at("failed_runs")) {
      h += "<tr><td>" + number(f.at("run")) + "</td><td>" + number(f.at("seed")) +
           "</td><td class=\"l\">" + htmlEscape(f.at("failure").get<std::string>()) +
           "</td><td class=\"l\">" + htmlEscape(f.at("detail").get<std::string>()) +
           "</td><td class=\"l\"><code>" + htmlEscape(f.at("replay").get<std::string>()) +
           "</code></td></tr>\n";
    }
    h += "</table>\n";
  }
  return h + "</body></html>\n";
}

}  // namespace uavsim::sim
