// fovea-vision-report: detection figures of CameraMatrixProvider + the vision chain on images the
// simulator renders with DD2010's pixel noise (seeded, so the figures are reproducible).
// Run from the repository root. `--json` prints the same figures as one JSON object.

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "VisionMeasures.h"

int main(int argc, char** argv) {
  const bool json = argc > 1 && std::strcmp(argv[1], "--json") == 0;
  std::vector<ObstacleFigures> obstacles;
  for (const double d : {1.0, 2.0, 3.0}) obstacles.push_back(measureObstacle(d, 30));
  std::vector<BallFigures> balls;
  for (const double d : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) balls.push_back(measureBall(d, 30));
  const EmptyFieldFigures empty = measureEmptyField(30);

  if (json) {
    std::printf("{\"obstacles\": [");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const auto& o = obstacles[i];
      std::printf("%s{\"distance\": %.1f, \"frames\": %d, \"endpoints\": %d, \"missedFrames\": %d, \"meanError\": %.4f, "
                  "\"maxError\": %.4f, \"meanRadialSigma\": %.4f}",
                  i ? ", " : "", o.distance, o.frames, o.endpoints, o.misses, o.meanError, o.maxError, o.meanSigma);
    }
    std::printf("], \"ball\": [");
    for (std::size_t i = 0; i < balls.size(); ++i) {
      const auto& b = balls[i];
      std::printf("%s{\"distance\": %.1f, \"frames\": %d, \"rate\": %.3f, \"meanError\": %.4f, \"maxError\": %.4f}", i ? ", " : "",
                  b.distance, b.frames, double(b.detections) / b.frames, b.meanError, b.maxError);
    }
    std::printf("], \"emptyField\": {\"frames\": %d, \"scanlinesPerFrame\": %.1f, \"obstaclePointsPerFrame\": %.3f, "
                "\"falseBallsPerFrame\": %.3f}}\n",
                empty.frames, double(empty.scanlines) / empty.frames, double(empty.obstaclePoints) / empty.frames,
                double(empty.ballDetections) / empty.frames);
    return 0;
  }
  std::printf("Obstacle pole (r = 0.1 m) straight ahead, endpoint error = | |end - axis| - r |\n");
  std::printf("  distance  frames  endpoints  missed  mean err  max err  claimed sigma\n");
  for (const auto& o : obstacles) {
    std::printf("  %6.1f m  %6d  %9d  %6d  %6.3f m  %5.3f m  %9.3f m\n", o.distance, o.frames, o.endpoints, o.misses, o.meanError,
                o.maxError, o.meanSigma);
  }
  std::printf("\nBall (0.065 m) detection\n  distance  frames  rate    mean err  max err\n");
  for (const auto& b : balls) {
    std::printf("  %6.1f m  %6d  %5.1f%%  %6.3f m  %5.3f m\n", b.distance, b.frames, 100.0 * b.detections / b.frames, b.meanError,
                b.maxError);
  }
  std::printf("\nEmpty field, head sweeping: %d frames, %.1f scanlines/frame, %.3f false obstacle points/frame, %.3f false balls/frame\n",
              empty.frames, double(empty.scanlines) / empty.frames, double(empty.obstaclePoints) / empty.frames,
              double(empty.ballDetections) / empty.frames);
  return 0;
}
