// Verilator harness of harris-hdl: drives a top level from a stimulus file
// and prints its events. Built by `harris-hdl` (src/verilator.rs), with
// -DTOP_HEADER and -DTOP_CLASS.
//
// usage: sim STIMULUS.hex THRESHOLD DRAIN STALL_PPM SEED [COVERAGE.dat [OUT.vcd PERIOD_PS]]
//   In each clock the event sink stalls (event_ready low) with probability
//   STALL_PPM / 1e6 (xorshift from SEED), and takes the record shown when
//   it does not (valid/ready, ready latency 0); the source honours pixel_ready
//   (ready latency 1): a valid pixel of the stimulus waits, the source
//   idling, while the clock before had pixel_ready low. DRAIN idle clocks
//   follow the stimulus.
//   Built with -DCOVERAGE (and --coverage-toggle), it zeroes the toggle
//   counts at the first frame_done and writes them to COVERAGE.dat at the
//   end, so they cover the frames after the first.
//   STIMULUS.hex: one line per clock, {prune_num, width, height, reset,
//   sof, pixel_valid, pixel} (12, 13, 13, 1, 1, 1, 8 bits) in hex (`//`
//   lines ignored), as `harris-hdl export` writes it.
// output, one line per record:  C x y score  |  F consumed [pruned frame_max t]
// (`consumed`: stimulus lines taken when the frame-end record came out),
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
    if (argc != 6 && argc != 7 && argc != 9) {
        std::fprintf(stderr, "usage: %s STIMULUS.hex THRESHOLD DRAIN STALL_PPM SEED [COVERAGE.dat [OUT.vcd PERIOD_PS]]\n", argv[0]);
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
    const uint64_t stall_ppm = std::strtoull(argv[4], nullptr, 10);
    uint64_t rng = std::strtoull(argv[5], nullptr, 10) * 0x9e3779b97f4a7c15ULL + 1;
    auto stall = [&]() {
        if (stall_ppm == 0) return false;
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        return (rng % 1000000) < stall_ppm;
    };

    VerilatedContext ctx;
#ifdef TRACE
    ctx.traceEverOn(true);
#endif
    TOP_CLASS top(&ctx);
#ifdef TRACE
    VerilatedVcdC vcd;
    const uint64_t half = argc == 9 ? std::strtoull(argv[8], nullptr, 10) / 2 : 5000;
    uint64_t now = 0;
    bool tracing = false;
    if (argc == 9) top.trace(&vcd, 99);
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
    size_t consumed = 0, idle = 0, i = 0;
    bool ready = true;
    // The record shown is taken at a clock's edge if the sink is ready.
    auto take = [&]() {
        if (top.event_ready && top.event_valid && !top.event_eof) {
            std::printf("C %u %u %u\n", (unsigned)top.event_x, (unsigned)top.event_y, (unsigned)top.event_score);
        }
        if (top.event_ready && top.event_valid && top.event_eof) {
#ifdef COVERAGE
            if (!measuring) {
                ctx.coveragep()->zero();
                measuring = true;
                measured_from = i;
#ifdef TRACE
                if (argc == 9) {
                    vcd.open(argv[7]);
                    tracing = true;
                    now = 0;
                }
#endif
            }
#endif
            std::printf("F %zu %u %u %u\n", consumed, (unsigned)top.event_pruned, (unsigned)top.event_frame_max,
                        (unsigned)top.event_prune_threshold);
        }
    };
    for (; idle < drain; ++i) {
        unsigned long long w = consumed < stim.size() ? stim[consumed] : 0;
        if (consumed < stim.size()) {
            if (((w >> 8) & 1) && !ready) {
                w &= ~0x7ffULL;  // the pixel waits: an idle clock
            } else {
                ++consumed;
            }
        } else {
            ++idle;
        }
        top.clock = 0;
        top.event_ready = !stall();
        top.prune_num = (w >> 37) & 0xfff;
        top.width = (w >> 24) & 0x1fff;
        top.height = (w >> 11) & 0x1fff;
        top.reset = (w >> 10) & 1;
        top.sof = (w >> 9) & 1;
        top.pixel_valid = (w >> 8) & 1;
        top.pixel = w & 0xff;
        top.eval();
        take();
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
        ready = top.pixel_ready;
    }
    // A record shown after the last edge goes to a ready sink, without a
    // clock of its own (so the clocks are the stimulus and the drain).
    top.event_ready = 1;
    take();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("clocks %zu\n", i);
    std::printf("seconds %.6f\n", seconds);
#ifdef TRACE
    if (tracing) vcd.close();
#endif
#ifdef COVERAGE
    if (argc >= 7) ctx.coveragep()->write(argv[6]);
    std::printf("measured %zu\n", i - measured_from);
#endif
    top.final();
    return 0;
}
