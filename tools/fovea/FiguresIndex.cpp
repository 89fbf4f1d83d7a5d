// DIR/index.html of `fovea run --snapshots DIR`: the snapshots as one sheet, a row per snapshot
// and a column per kind of figure. Plain HTML and CSS with a few lines of inline script for the
// kind switches and the thumbnail size; without script every figure shows.
#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "Figures.h"

namespace fovea::cli {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", value);
  return text;
}

std::string fileName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

/// A panel's name without what it shares with its figure: gaze_000030_a_occupancy.png beside
/// gaze_000030.png is "a_occupancy".
std::string panelName(const std::string& panel, const std::string& figure) {
  const std::string name = fileName(panel);
  const std::string stem = fileName(figure).substr(0, fileName(figure).rfind('.')) + "_";
  if (name.rfind(stem, 0) != 0) return name;
  const std::string rest = name.substr(stem.size());
  return rest.substr(0, rest.rfind('.'));
}

const SnapshotRecord::Figures* figuresOf(const SnapshotRecord& record, const std::string& kind) {
  for (const auto& f : record.figures)
    if (f.kind == kind) return &f;
  return nullptr;
}

constexpr const char* kStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 0; background: #f2f2f2; color: #1e1e1e; }
header { position: sticky; top: 0; z-index: 1; background: #2d2d2d; color: #fff; padding: 8px 16px; }
header h1 { font-size: 17px; margin: 0 0 4px; }
header p { margin: 2px 0; }
header a { color: #9cd0ff; }
header label { margin-right: 14px; white-space: nowrap; }
main { padding: 8px 16px; }
dl.kinds { display: grid; grid-template-columns: max-content auto; gap: 2px 12px; margin: 4px 0 12px; }
dl.kinds dt { font-weight: bold; }
dl.kinds dd { margin: 0; }
table { border-collapse: collapse; }
th, td { padding: 6px; vertical-align: top; text-align: left; }
thead th { background: #d8d8d8; }
tbody tr:nth-child(even) { background: #e6e6e6; }
td.when { white-space: nowrap; font-variant-numeric: tabular-nums; }
td.when a { font-weight: bold; color: inherit; }
figure { margin: 0 0 6px; }
figure img { display: block; width: var(--thumb, 200px); height: auto; border: 1px solid #888; background: #fff; }
figcaption { font-size: 12px; color: #444; max-width: var(--thumb, 200px); }
.panels { font-size: 12px; }
.panels a { margin-right: 6px; }
tr:target { outline: 3px solid #e0a000; }
)";

constexpr const char* kScript = R"(
document.querySelectorAll('input[data-kind]').forEach(function (box) {
  box.addEventListener('change', function () {
    document.body.classList.toggle('hide-' + box.dataset.kind, !box.checked);
  });
});
var size = document.getElementById('size');
size.addEventListener('input', function () {
  document.body.style.setProperty('--thumb', size.value + 'px');
});
)";

}  // namespace

const std::vector<std::pair<std::string, std::string>>& snapshotKinds() {
  static const std::vector<std::pair<std::string, std::string>> kinds = {
      {"camera", "the rendered camera image"},
      {"vision", "the vision chain's debug image (Fig. 3 (b)) and the sensor model in the field (Fig. 3 (c))"},
      {"maps", "the occupancy layers and the fused map (Fig. 4), free white, unknown grey, occupied black"},
      {"gaze",
       "the entropy maps of active gaze control (Fig. 5): occupancy, static, dynamic, fused with the candidates"},
      {"top", "the top view of the field: true and estimated poses, ObstacleList, ball, field of view, gaze target"},
  };
  return kinds;
}

std::string snapshotIndexHtml(const std::vector<SnapshotRecord>& records, const SnapshotIndexInfo& info) {
  // Only the kinds some snapshot has get a column.
  std::vector<std::pair<std::string, std::string>> kinds;
  for (const auto& kind : snapshotKinds()) {
    const auto count = std::count_if(records.begin(), records.end(),
                                     [&](const SnapshotRecord& r) { return figuresOf(r, kind.first); });
    if (count > 0) kinds.push_back(kind);
  }
  std::set<std::string> robots;
  for (const SnapshotRecord& r : records) robots.insert(r.robot);
  std::string robotList;
  for (const std::string& r : robots) robotList += (robotList.empty() ? "" : ", ") + r;

  std::ostringstream html;
  const std::string title = info.title.empty() ? std::string("fovea run") : info.title;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>Snapshots: " << escaped(title) << "</title>\n<style>" << kStyle;
  for (const auto& kind : kinds) html << "body.hide-" << kind.first << " .k-" << kind.first << " { display: none; }\n";
  html << "</style>\n</head>\n<body>\n<header>\n<h1>Snapshots: " << escaped(title) << "</h1>\n<p>";
  if (records.empty()) {
    html << "No snapshot was taken.";
  } else {
    html << records.size() << " snapshots of " << escaped(robotList) << ", cycles " << records.front().cycle << " to "
         << records.back().cycle << " (t = " << seconds(records.front().time) << " to " << seconds(records.back().time)
         << ", simulated).";
  }
  if (!info.video.empty())
    html << " Animation of the top views: <a href=\"" << escaped(info.video) << "\">" << escaped(info.video) << "</a>.";
  if (!info.lastPanels.empty()) {
    html << " Fig. 4 panels of the last snapshot:";
    for (const std::string& panel : info.lastPanels)
      html << " <a href=\"" << escaped(panel) << "\">" << escaped(fileName(panel)) << "</a>";
    html << ".";
  }
  html << "</p>\n<p>Show:";
  for (const auto& kind : kinds) {
    html << " <label><input type=\"checkbox\" data-kind=\"" << kind.first << "\" checked> " << kind.first << "</label>";
  }
  html << " <label>thumbnails <input type=\"range\" id=\"size\" min=\"120\" max=\"900\" step=\"20\" "
          "value=\"200\"></label></p>\n"
       << "</header>\n<main>\n<dl class=\"kinds\">\n";
  for (const auto& kind : kinds) {
    html << "<dt class=\"k-" << kind.first << "\">" << kind.first << "/</dt><dd class=\"k-" << kind.first << "\">"
         << escaped(kind.second) << "</dd>\n";
  }
  html << "</dl>\n<table>\n<thead><tr><th>snapshot</th>";
  for (const auto& kind : kinds) html << "<th class=\"k-" << kind.first << "\">" << kind.first << "</th>";
  html << "</tr></thead>\n<tbody>\n";
  for (const SnapshotRecord& r : records) {
    char id[32];
    std::snprintf(id, sizeof id, "cycle-%llu", static_cast<unsigned long long>(r.cycle));
    const std::string when = "cycle " + std::to_string(r.cycle) + ", t = " + seconds(r.time) + ", " + r.robot;
    html << "<tr id=\"" << id << "\"><td class=\"when\"><a href=\"#" << id << "\">cycle " << r.cycle
         << "</a><br>t = " << seconds(r.time) << "<br>" << escaped(r.robot) << "</td>";
    for (const auto& kind : kinds) {
      html << "<td class=\"k-" << kind.first << "\">";
      if (const SnapshotRecord::Figures* f = figuresOf(r, kind.first)) {
        for (const std::string& file : f->shown) {
          const std::string label = fileName(file) + ": " + when;
          html << "<figure><a href=\"" << escaped(file) << "\"><img src=\"" << escaped(file)
               << "\" loading=\"lazy\" alt=\"" << escaped(label) << "\"></a><figcaption>" << escaped(label)
               << "</figcaption></figure>";
        }
        if (!f->linked.empty()) {
          html << "<div class=\"panels\">panels:";
          for (const std::string& file : f->linked) {
            const std::string name = f->shown.empty() ? fileName(file) : panelName(file, f->shown.front());
            html << " <a href=\"" << escaped(file) << "\">" << escaped(name) << "</a>";
          }
          html << "</div>";
        }
      }
      html << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</tbody>\n</table>\n</main>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
  return html.str();
}

}  // namespace fovea::cli
