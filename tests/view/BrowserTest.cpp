// The viewer's page in a real browser: headless Chromium driven over the DevTools protocol.
#include <gtest/gtest.h>

#include <boost/beast/core/detail/base64.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ViewClient.h"

namespace {

using fovea::testing::TemporaryDirectory;
using fovea::viewtest::Background;
using fovea::viewtest::httpGet;
using fovea::viewtest::WsClient;
using nlohmann::json;

const std::string kFovea = FOVEA_EXECUTABLE;

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const auto r = fovea::testing::runProgram(std::string("command -v ") + name);
    if (r.status == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
  }
  return "";
}

/// One page of a headless Chromium, driven over the DevTools protocol. Collects the console
/// errors and uncaught exceptions the page reports.
class Browser {
 public:
  Browser(const std::string& binary, const std::string& url, const TemporaryDirectory& dir)
      : process_(binary +
                     " --headless --no-sandbox --disable-gpu --no-first-run --window-size=1600,1200 "
                     "--remote-debugging-port=0 --user-data-dir=" +
                     (dir / "profile").string() + " '" + url + "'",
                 dir, "chromium") {
    const auto port = static_cast<unsigned short>(
        std::stoi(process_.await(R"(DevTools listening on ws://127\.0\.0\.1:(\d+)/)", std::chrono::seconds(30), true)));
    std::string path;
    for (int i = 0; i < 100 && path.empty(); ++i) {
      for (const json& target : json::parse(httpGet(port, "/json/list")))
        if (target["type"] == "page") path = target["webSocketDebuggerUrl"].get<std::string>();
      if (path.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (path.empty()) throw std::runtime_error("Chromium has no page");
    path = path.substr(path.find("/devtools/"));
    devtools_ = std::make_unique<WsClient>(port, path);
    call("Runtime.enable");
    call("Log.enable");
  }

  json call(const std::string& method, const json& params = json::object()) {
    const int id = ++lastId_;
    devtools_->send(json{{"id", id}, {"method", method}, {"params", params}}.dump());
    for (;;) {
      const json message = json::parse(devtools_->read(std::chrono::seconds(30)).data);
      if (message.contains("id") && message["id"] == id) {
        if (message.contains("error")) throw std::runtime_error(method + ": " + message["error"].dump());
        return message["result"];
      }
      note(message);
    }
  }

  /// The value of a JavaScript expression in the page.
  json evaluate(const std::string& expression) {
    const json result =
        call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}});
    if (result.contains("exceptionDetails"))
      throw std::runtime_error(expression + ": " + result["exceptionDetails"].dump());
    return result["result"].contains("value") ? result["result"]["value"] : json();
  }

  /// Waits up to `timeout` for `condition` (a JavaScript expression) to be true.
  bool waitFor(const std::string& condition, std::chrono::seconds timeout = std::chrono::seconds(20)) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (evaluate("Boolean(" + condition + ")") == true) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }

  /// Every canvas of the page and whether it has at least two different pixel values.
  json canvases() {
    return evaluate(R"([...document.querySelectorAll('canvas')].map((c) => {
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let drawn = false;
      for (let i = 4; i < d.length && !drawn; i += 4)
        drawn = d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2] || d[i + 3] !== d[3];
      return { id: c.id, drawn };
    }))");
  }

  /// The whole page as PNG: the window grown to the page's height first, so that the layout has
  /// no scroll bar (capturing beyond the viewport would cut a scroll bar's width off the right).
  void screenshot(const std::string& file) {
    const json size = evaluate("[document.documentElement.scrollWidth, document.documentElement.scrollHeight]");
    call("Emulation.setDeviceMetricsOverride",
         {{"width", size[0]}, {"height", size[1]}, {"deviceScaleFactor", 1}, {"mobile", false}});
    const std::string data = call("Page.captureScreenshot", {{"format", "png"}})["data"];
    std::string png(boost::beast::detail::base64::decoded_size(data.size()), '\0');
    png.resize(boost::beast::detail::base64::decode(png.data(), data.data(), data.size()).first);
    std::ofstream(file, std::ios::binary) << png;
  }

  const std::vector<std::string>& errors() {
    evaluate("0");  // collects the events that arrived meanwhile
    return errors_;
  }

 private:
  void note(const json& event) {
    const std::string method = event.value("method", "");
    if (method == "Runtime.exceptionThrown") errors_.push_back(event["params"]["exceptionDetails"].dump());
    if (method == "Runtime.consoleAPICalled" && event["params"]["type"] == "error")
      errors_.push_back(event["params"]["args"].dump());
    if (method == "Log.entryAdded" && event["params"]["entry"]["level"] == "error")
      errors_.push_back(event["params"]["entry"]["text"]);
  }

  Background process_;
  std::unique_ptr<WsClient> devtools_;
  int lastId_ = 0;
  std::vector<std::string> errors_;
};

std::string viewerUrl(Background& program) { return program.await(R"(viewer: (http://127\.0\.0\.1:\d+/))"); }

void expectEveryCanvasDrawn(Browser& browser, std::size_t count) {
  const json canvases = browser.canvases();
  EXPECT_EQ(canvases.size(), count) << canvases.dump();
  for (const json& c : canvases) EXPECT_TRUE(c["drawn"]) << c["id"];
}

TEST(Browser, LiveRunShowsEveryFigureAndPauses) {
  const std::string binary = chromium();
  if (binary.empty()) GTEST_SKIP() << "Chromium is not installed (tools/setup installs Debian's chromium package)";
  TemporaryDirectory dir("fovea-browser");
  // --view-nice 0: the page must get frames even where the test shares the machine's cores with
  // others (at the default 19 a saturated machine starves it, docs/viewer.md).
  Background run(kFovea + " run configs/paper.yaml --realtime --cycles 1800 --view 0 --view-nice 0", dir, "run");
  const std::string url = viewerUrl(run);
  Browser browser(binary, url, dir);
  // The top view, the three layers and the fused map, the entropy map, the camera and vision
  // images, and the timing bars.
  ASSERT_TRUE(
      browser.waitFor("window.fovea && fovea.states > 2 && document.querySelectorAll('figure canvas').length === 8"))
      << browser.evaluate("document.body.innerText");
  ASSERT_TRUE(browser.waitFor("fovea.images >= 16"));
  expectEveryCanvasDrawn(browser, 9);
  EXPECT_EQ(browser.evaluate("document.getElementById('robot').options.length"), 3);
  EXPECT_EQ(browser.evaluate("document.getElementById('slider').hidden"), true);

  browser.evaluate("document.getElementById('pause').click()");
  ASSERT_TRUE(browser.waitFor("fovea.state.paused"));
  const json paused = browser.evaluate("fovea.state.cycle");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_EQ(browser.evaluate("fovea.state.cycle"), paused);
  EXPECT_EQ(json::parse(
                httpGet(static_cast<unsigned short>(std::stoi(url.substr(url.rfind(':') + 1))), "/api/state"))["cycle"],
            paused);
  browser.evaluate("document.getElementById('step').click()");
  EXPECT_TRUE(browser.waitFor("fovea.state.cycle === " + paused.dump() + " + 1"));
  browser.evaluate("document.getElementById('play').click()");
  EXPECT_TRUE(browser.waitFor("!fovea.state.paused && fovea.state.cycle > " + paused.dump() + " + 1"));

  // Nothing runs past the window's right edge: the metrics' values, the timing bars.
  EXPECT_EQ(browser.evaluate("JSON.stringify([document.documentElement.scrollWidth, "
                             "document.documentElement.clientWidth, "
                             "Math.ceil(document.getElementById('metrics').getBoundingClientRect().right), "
                             "Math.ceil(document.getElementById('timing').getBoundingClientRect().right)])"),
            browser.evaluate("{ const w = document.documentElement.clientWidth; "
                             "JSON.stringify([w, w, Math.min(w, Math.ceil(document.getElementById('metrics')"
                             ".getBoundingClientRect().right)), Math.min(w, Math.ceil(document.getElementById("
                             "'timing').getBoundingClientRect().right))]) }"));

  if (const char* file = std::getenv("FOVEA_VIEW_SCREENSHOT")) {
    // Past the Evaluator's warm-up (10 s), so that the metrics table has figures in it.
    browser.waitFor("fovea.state.time > 12", std::chrono::seconds(40));
    browser.screenshot(file);
  }
  EXPECT_EQ(browser.errors(), std::vector<std::string>{});
}

TEST(Browser, LogSliderMovesTheTime) {
  const std::string binary = chromium();
  if (binary.empty()) GTEST_SKIP() << "Chromium is not installed (tools/setup installs Debian's chromium package)";
  TemporaryDirectory dir("fovea-browser");
  const std::string log = (dir / "run.log").string();
  const auto record = fovea::testing::runProgram(kFovea + " run configs/paper.yaml --cycles 45 --log " + log);
  ASSERT_EQ(record.status, 0) << record.err;
  Background view(kFovea + " view " + log + " --port 0 --view-nice 0", dir, "view");
  Browser browser(binary, viewerUrl(view), dir);
  ASSERT_TRUE(browser.waitFor("window.fovea && fovea.images >= 2 && !document.getElementById('slider').hidden"));
  EXPECT_EQ(browser.evaluate("[document.getElementById('slider').min, document.getElementById('slider').max]"),
            json({"0", "44"}));
  browser.evaluate("document.getElementById('pause').click()");
  ASSERT_TRUE(browser.waitFor("fovea.state.paused"));
  for (int cycle : {30, 10, 44}) {
    browser.evaluate("{ const s = document.getElementById('slider'); s.value = '" + std::to_string(cycle) +
                     "'; s.dispatchEvent(new Event('change')); }");
    ASSERT_TRUE(browser.waitFor("fovea.state.cycle === " + std::to_string(cycle))) << cycle;
    // The recorded FrameInfo of that cycle.
    EXPECT_NEAR(browser.evaluate("fovea.state.time").get<double>(), cycle * 0.033, 1e-9);
  }
  EXPECT_TRUE(browser.evaluate("fovea.state.atEnd"));
  // Without --config the recording alone: camera image, top view with the truth, timing.
  ASSERT_TRUE(browser.waitFor("document.querySelectorAll('figure canvas').length === 2"));
  expectEveryCanvasDrawn(browser, 3);
  EXPECT_EQ(browser.errors(), std::vector<std::string>{});
}

}  // namespace
