// fovea-vision-report: detection figures of CameraMatrixProvider + the vision chain on images the
// simulator renders with DD2010's pixel noise (seeded, so the figures are reproducible), and the
// line perceptor's figures on the 2024 field (tests/perception/LineMeasures.h).
// Run from the repository root. `--json` prints the same figures as one JSON object; `--posts`
// only the ball and goal post figures, flat light against the sports hall.

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "LineMeasures.h"
#include "VisionMeasures.h"

namespace {

// Ball and goal posts from random views on the 2024 field, flat light against the sports hall.
void ballAndPosts() {
  std::printf("\nBall and goal posts, 2024 field, 90 random views per seed\n");
  std::printf(
      "  light  seed  balls in view / found / false  posts in view / found / false (off the carpet)  obstacle ends "
      "(off the carpet)\n");
  for (const bool hall : {false, true}) {
    for (const std::uint64_t seed : {1, 2, 3}) {
      const BallAndPostFigures b = measureBallAndPosts(90, seed, hall);
      std::printf("  %s  %4d  %13d / %d / %d  %13d / %d / %d (%d)  %13d (%d)\n", hall ? "hall " : "flat ",
                  static_cast<int>(seed), b.ballsInView, b.ballsFound, b.falseBalls, b.postsInView, b.postsFound,
                  b.falsePosts, b.falsePostsOffCarpet, b.obstacleEnds, b.obstacleEndsOffCarpet);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // `--posts` prints the ball and goal post figures only (the quick look at the lighting's cost).
  if (argc > 1 && std::strcmp(argv[1], "--posts") == 0) {
    ballAndPosts();
    return 0;
  }
  const bool json = argc > 1 && std::strcmp(argv[1], "--json") == 0;
  std::vector<ObstacleFigures> obstacles;
  for (const double d : {1.0, 2.0, 3.0}) obstacles.push_back(measureObstacle(d, 30));
  std::vector<BallFigures> balls;
  for (const double d : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) balls.push_back(measureBall(d, 30));
  const EmptyFieldFigures empty = measureEmptyField(30);
  const LineFigures lines = measureLines(100);

  if (json) {
    std::printf("{\"obstacles\": [");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const auto& o = obstacles[i];
      std::printf(
          "%s{\"distance\": %.1f, \"frames\": %d, \"endpoints\": %d, \"missedFrames\": %d, \"meanError\": %.4f, "
          "\"maxError\": %.4f, \"meanRadialSigma\": %.4f}",
          i ? ", " : "", o.distance, o.frames, o.endpoints, o.misses, o.meanError, o.maxError, o.meanSigma);
    }
    std::printf("], \"ball\": [");
    for (std::size_t i = 0; i < balls.size(); ++i) {
      const auto& b = balls[i];
      std::printf("%s{\"distance\": %.1f, \"frames\": %d, \"rate\": %.3f, \"meanError\": %.4f, \"maxError\": %.4f}",
                  i ? ", " : "", b.distance, b.frames, double(b.detections) / b.frames, b.meanError, b.maxError);
    }
    std::printf(
        "], \"emptyField\": {\"frames\": %d, \"scanlinesPerFrame\": %.1f, \"obstaclePointsPerFrame\": %.3f, "
        "\"falseBallsPerFrame\": %.3f}, ",
        empty.frames, double(empty.scanlines) / empty.frames, double(empty.obstaclePoints) / empty.frames,
        double(empty.ballDetections) / empty.frames);
    std::printf("\"lines\": {\"frames\": %d, \"bands\": [", lines.frames);
    for (std::size_t i = 0; i < lines.bands.size(); ++i) {
      const auto& b = lines.bands[i];
      std::printf(
          "%s{\"from\": %.0f, \"to\": %.0f, \"endpoints\": %d, \"meanEndpointError\": %.4f, "
          "\"maxEndpointError\": %.4f, \"visibleIntersections\": %d, \"found\": %d, \"false\": %d, "
          "\"meanIntersectionError\": %.4f}",
          i ? ", " : "", b.lo, b.hi, b.endpoints, b.meanEndpointError, b.maxEndpointError, b.visibleIntersections,
          b.found, b.falseIntersections, b.meanIntersectionError);
    }
    std::printf(
        "], \"circle\": {\"visible\": %d, \"found\": %d, \"false\": %d, \"meanError\": %.4f}, "
        "\"marks\": {\"visible\": %d, \"found\": %d, \"false\": %d}}}\n",
        lines.circleVisible, lines.circleFound, lines.circleFalse, lines.meanCircleError, lines.marksVisible,
        lines.marksFound, lines.marksFalse);
    return 0;
  }
  std::printf("Obstacle pole (r = 0.1 m) straight ahead, endpoint error = | |end - axis| - r |\n");
  std::printf("  distance  frames  endpoints  missed  mean err  max err  claimed sigma\n");
  for (const auto& o : obstacles) {
    std::printf("  %6.1f m  %6d  %9d  %6d  %6.3f m  %5.3f m  %9.3f m\n", o.distance, o.frames, o.endpoints, o.misses,
                o.meanError, o.maxError, o.meanSigma);
  }
  std::printf("\nBall (0.065 m) detection\n  distance  frames  rate    mean err  max err\n");
  for (const auto& b : balls) {
    std::printf("  %6.1f m  %6d  %5.1f%%  %6.3f m  %5.3f m\n", b.distance, b.frames, 100.0 * b.detections / b.frames,
                b.meanError, b.maxError);
  }
  std::printf(
      "\nEmpty field, head sweeping: %d frames, %.1f scanlines/frame, %.3f false obstacle points/frame, %.3f false "
      "balls/frame\n",
      empty.frames, double(empty.scanlines) / empty.frames, double(empty.obstaclePoints) / empty.frames,
      double(empty.ballDetections) / empty.frames);
  // Seeds 2 and 3 are other random views: the spread of the figures over scenes. The same views
  // again in the sports hall (configs/scenarios/kidsize-2024-hall.yaml) show what its light costs.
  for (const bool hall : {false, true})
    for (const std::uint64_t seed : {1, 2, 3}) {
      const LineFigures l = seed == 1 && !hall ? lines : measureLines(100, seed, hall);
      std::printf(
          "\nField lines, 2024 field, %s, %d random views (seed %d); end error = distance from the nearest painted "
          "line\n",
          hall ? "hall lighting" : "flat light", l.frames, static_cast<int>(seed));
      std::printf("  band     ends  mean end err  max end err  intersections visible/found/false  mean err\n");
      for (const auto& b : l.bands) {
        std::printf("  %.0f-%.0f m  %5d  %9.3f m  %9.3f m  %14d / %d / %d  %8.3f m\n", b.lo, b.hi, b.endpoints,
                    b.meanEndpointError, b.maxEndpointError, b.visibleIntersections, b.found, b.falseIntersections,
                    b.meanIntersectionError);
      }
      std::printf("  centre circle: %d views show it, found in %d (mean centre error %.3f m), %d false\n",
                  l.circleVisible, l.circleFound, l.meanCircleError, l.circleFalse);
      std::printf("  marks within 3 m: %d in view, %d found, %d false\n", l.marksVisible, l.marksFound, l.marksFalse);
    }
  ballAndPosts();
  return 0;
}
