// The symmetry of the 2024 field resolved by the team (docs/localization.md, "Symmetry"): the
// mirror kidnap of MirrorRun.h with the teammates' ball check on and off, seeds 1-5 unless given:
// build/bin/fovea-mirror-report [--robot N] [SEEDS] (run from the repository root). `--robot N`
// carries the N-th cognition robot instead of self (1: keeper, 2: supporter): then a mirrored
// teammate sends a bad ball to the others, which must not flip.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "MirrorRun.h"

int main(int argc, char** argv) {
  std::vector<std::uint64_t> seeds;
  std::size_t kidnapped = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--robot" && i + 1 < argc) {
      kidnapped = std::strtoull(argv[++i], nullptr, 10);
      if (kidnapped > 2) {
        std::fprintf(stderr, "--robot must be 0 (self), 1 (keeper) or 2 (supporter)\n");
        return 2;
      }
    } else {
      seeds.push_back(std::strtoull(argv[i], nullptr, 10));
    }
  }
  if (seeds.empty()) seeds = {1, 2, 3, 4, 5};
  static const char* kNames[] = {"self", "keeper", "supporter"};
  std::printf("kidnap of '%s' onto its mirrored pose at %.0f s, runs of %.0f s\n", kNames[kidnapped],
              mirror_run::kKidnapTime, mirror_run::kDuration);
  std::printf("| team ball check | seed | recovery | flips / false | tracking RMSE (not kidnapped) [m] |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const bool check : {true, false}) {
    double sum = 0.0;
    int recovered = 0;
    int flips = 0;
    int falseFlips = 0;
    for (const std::uint64_t seed : seeds) {
      const mirror_run::Figures f = mirror_run::measure(check, seed, kidnapped);
      std::printf("| %s | %llu | %s | %d / %d | %.3f |\n", check ? "on" : "off", static_cast<unsigned long long>(seed),
                  seconds(f.recovery).c_str(), f.flips, f.falseFlips, f.trackingRmse);
      std::fflush(stdout);
      if (f.recovery) {
        sum += *f.recovery;
        ++recovered;
      }
      flips += f.flips;
      falseFlips += f.falseFlips;
    }
    std::printf("check %s: recovered %d of %zu, mean recovery %s, flips %d, false flips %d\n", check ? "on" : "off",
                recovered, seeds.size(), recovered > 0 ? seconds(sum / recovered).c_str() : "-", flips, falseFlips);
  }
  return 0;
}
