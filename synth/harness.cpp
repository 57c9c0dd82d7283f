// Verilator harness of harris-hdl: drives a top level from a stimulus file
// and prints its events. Built by `harris-hdl` (src/verilator.rs), with
// -DTOP_HEADER, -DTOP_CLASS and, for the proposed tops, -DHAS_STATS.
//
// usage: sim STIMULUS.hex THRESHOLD DRAIN [COVERAGE.dat [OUT.vcd PERIOD_PS]]
//   Built with -DCOVERAGE (and --coverage-toggle), it zeroes the toggle
//   counts at the first frame_done and writes them to COVERAGE.dat at the
//   end, so they cover the frames after the first.
//   STIMULUS.hex: one line per clock, {width, height, reset, sof,
//   pixel_valid, pixel} (13, 13, 1, 1, 1, 8 bits) in hex (`//` lines
//   ignored), as `harris-hdl export` writes it.
// output, one line per event:  C x y score  |  F clock [pruned frame_max t]
// (`clock`: the index of the clock whose edge ended the frame),
// then `clocks N` and `seconds S` (the clock loop alone).
#include TOP_HEADER
#include "verilated.h"
#ifdef COVERAGE
#include "verilated_cov.h"
#endif
#ifdef TRACE
#include "verilated_vcd_c.h"
#endif
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 4 && argc != 5 && argc != 7) {
        std::fprintf(stderr, "usage: %s STIMULUS.hex THRESHOLD DRAIN [COVERAGE.dat]\n", argv[0]);
        return 2;
    }
    std::FILE* f = std::fopen(argv[1], "r");
    if (!f) {
        std::perror(argv[1]);
        return 2;
    }
    std::vector<unsigned long long> stim;
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
        if (line[0] == '/' || line[0] == '\n') continue;
        stim.push_back(std::strtoull(line, nullptr, 16));
    }
    std::fclose(f);
    const unsigned threshold = static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10));
    const size_t drain = static_cast<size_t>(std::strtoul(argv[3], nullptr, 10));

    VerilatedContext ctx;
#ifdef TRACE
    ctx.traceEverOn(true);
#endif
    TOP_CLASS top(&ctx);
#ifdef TRACE
    VerilatedVcdC vcd;
    const uint64_t half = argc == 7 ? std::strtoull(argv[6], nullptr, 10) / 2 : 5000;
    uint64_t now = 0;
    bool tracing = false;
    if (argc == 7) top.trace(&vcd, 99);
#endif
    top.threshold = threshold;
    top.clock = 0;
    top.eval();
    static char out[1 << 16];
    std::setvbuf(stdout, out, _IOFBF, sizeof out);
#ifdef COVERAGE
    bool measuring = false;
    size_t measured_from = 0;
#endif
    const auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < stim.size() + drain; ++i) {
        const unsigned long long w = i < stim.size() ? stim[i] : 0;
        top.clock = 0;
        top.width = (w >> 24) & 0x1fff;
        top.height = (w >> 11) & 0x1fff;
        top.reset = (w >> 10) & 1;
        top.sof = (w >> 9) & 1;
        top.pixel_valid = (w >> 8) & 1;
        top.pixel = w & 0xff;
        top.eval();
#ifdef TRACE
        if (tracing) vcd.dump(now);
        now += half;
#endif
        top.clock = 1;
        top.eval();
#ifdef TRACE
        if (tracing) vcd.dump(now);
        now += half;
#endif
        if (top.corner_valid) {
            std::printf("C %u %u %u\n", (unsigned)top.corner_x, (unsigned)top.corner_y, (unsigned)top.corner_score);
        }
        if (top.frame_done) {
#ifdef COVERAGE
            if (!measuring) {
                ctx.coveragep()->zero();
                measuring = true;
                measured_from = i + 1;
#ifdef TRACE
                if (argc == 7) {
                    vcd.open(argv[5]);
                    tracing = true;
                    now = 0;
                }
#endif
            }
#endif
#ifdef HAS_STATS
            std::printf("F %zu %u %u %u\n", i, (unsigned)top.stat_pruned, (unsigned)top.stat_frame_max,
                        (unsigned)top.stat_prune_threshold);
#else
            std::printf("F %zu\n", i);
#endif
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("clocks %zu\n", stim.size() + drain);
    std::printf("seconds %.6f\n", seconds);
#ifdef TRACE
    if (tracing) vcd.close();
#endif
#ifdef COVERAGE
    if (argc >= 5) ctx.coveragep()->write(argv[4]);
    std::printf("measured %zu\n", stim.size() + drain - measured_from);
#endif
    top.final();
    return 0;
}
