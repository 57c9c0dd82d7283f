// Verilator harness of harris-hdl's wrapped tops: plays a list of items as a
// video source and a host would, and prints the records the sink takes.
// Built by `harris-hdl` (src/verilator.rs) with -DTOP_HEADER, -DTOP_CLASS
// and -DAVALON or -DAXIS. The rules are those of src/stream.rs, clock for
// clock, with the same generator for the sink's stalls, so a run here and
// a native run give the same records and the same register reads.
//
// usage: sim ITEMS STALL SEED FRAMES DRAIN
//   ITEMS: one item per line: `B data first last` (a beat), `I` (an idle
//   clock), `W word value` (register write), `R word` (register read).
//   STALL: probability that the sink is not ready in a clock; SEED its
//   generator (SplitMix64). After the items, idle clocks until FRAMES frame
//   ends were taken or DRAIN clocks have passed.
// output: `C x y score` | `F pruned frame_max t` per record taken, `R value`
// per read, then `clocks N`, `irq N` (clocks with irq high), `seconds S`.
#include TOP_HEADER
#include "verilated.h"
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

struct Item {
    char kind;
    unsigned a, b, c;
};

struct Sink {
    uint64_t state;
    double p;
    uint64_t next() {
        state += 0x9e3779b97f4a7c15ULL;
        uint64_t z = state;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    bool ready() {
        if (!(p > 0.0)) return true;
        return !((double)(next() >> 11) / (double)(1ULL << 53) <= p);
    }
};

struct In {
    bool reset = false;
    unsigned data = 0;
    bool valid = false, first = false, last = false;
    unsigned address = 0;
    bool write = false;
    unsigned writedata = 0;
    bool read = false, aw_valid = false, w_valid = false, b_ready = false, ar_valid = false, r_ready = false;
};

static TOP_CLASS* top;
static Sink sink;
static uint64_t clocks = 0, irq_clocks = 0, ends = 0;

#ifdef AVALON
#define REC_VALID top->dout_valid
#define REC_DATA top->dout_data
#else
#define REC_VALID top->m_axis_tvalid
#define REC_DATA top->m_axis_tdata
#endif

// One clock with inputs `in`: the sink's draw, the record it takes, the edge.
static void clock(const In& in) {
    const bool ready = sink.ready();
    if (ready && REC_VALID) {
        const uint32_t w0 = REC_DATA[0], w1 = REC_DATA[1], w2 = REC_DATA[2];
        if (w2 >> 31) {
            std::printf("F %u %u %u\n", w2 & 0xffffff, w1 & 0x7fffff, w0);
            ++ends;
        } else {
            std::printf("C %u %u %u\n", (w1 >> 16) & 0xfff, w1 & 0xfff, w0);
        }
    }
    top->clock = 0;
    top->reset = in.reset;
#ifdef AVALON
    top->din_data = in.data;
    top->din_valid = in.valid;
    top->din_startofpacket = in.first;
    top->din_endofpacket = in.last;
    top->dout_ready = ready;
    top->csr_address = in.address;
    top->csr_write = in.write;
    top->csr_writedata = in.writedata;
    top->csr_read = in.read;
#else
    top->s_axis_tdata = in.data;
    top->s_axis_tvalid = in.valid;
    top->s_axis_tuser = in.first;
    top->s_axis_tlast = in.last;
    top->m_axis_tready = ready;
    top->s_axi_awaddr = in.address;
    top->s_axi_araddr = in.address;
    top->s_axi_awvalid = in.aw_valid;
    top->s_axi_wvalid = in.w_valid;
    top->s_axi_wdata = in.writedata;
    top->s_axi_wstrb = 15;
    top->s_axi_bready = in.b_ready;
    top->s_axi_arvalid = in.ar_valid;
    top->s_axi_rready = in.r_ready;
#endif
    top->eval();
    top->clock = 1;
    top->eval();
    ++clocks;
    irq_clocks += top->irq;
}

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "usage: %s ITEMS STALL SEED FRAMES DRAIN\n", argv[0]);
        return 2;
    }
    std::FILE* f = std::fopen(argv[1], "r");
    if (!f) {
        std::perror(argv[1]);
        return 2;
    }
    std::vector<Item> items;
    char line[128];
    while (std::fgets(line, sizeof line, f)) {
        Item it{line[0], 0, 0, 0};
        if (it.kind == '\n' || it.kind == '/') continue;
        std::sscanf(line + 1, "%u %u %u", &it.a, &it.b, &it.c);
        items.push_back(it);
    }
    std::fclose(f);
    sink.p = std::strtod(argv[2], nullptr);
    sink.state = std::strtoull(argv[3], nullptr, 10);
    const uint64_t frames = std::strtoull(argv[4], nullptr, 10);
    const uint64_t drain = std::strtoull(argv[5], nullptr, 10);

    VerilatedContext ctx;
    top = new TOP_CLASS(&ctx);
    top->clock = 0;
    top->eval();
    static char out[1 << 16];
    std::setvbuf(stdout, out, _IOFBF, sizeof out);
    const auto start = std::chrono::steady_clock::now();
    const In idle;
    In rst;
    rst.reset = true;
    clock(rst);
    clock(rst);
    clock(idle);
    for (const Item& it : items) {
        In in;
        switch (it.kind) {
        case 'I':
            clock(idle);
            break;
        case 'B':
            in.data = it.a;
            in.valid = true;
            in.first = it.b;
            in.last = it.c;
#ifdef AVALON
            while (!top->din_ready) clock(idle);
            clock(in);
#else
            for (;;) {
                const bool taken = top->s_axis_tready;
                clock(in);
                if (taken) break;
            }
#endif
            break;
        case 'W':
#ifdef AVALON
            in.address = it.a;
            in.write = true;
            in.writedata = it.b;
            clock(in);
#else
            {
                bool aw = false, wd = false;
                while (!(aw && wd)) {
                    In w;
                    w.address = it.a * 4;
                    w.aw_valid = !aw;
                    w.w_valid = !wd;
                    w.writedata = it.b;
                    const bool a = top->s_axi_awready, d = top->s_axi_wready;
                    clock(w);
                    aw = aw || a;
                    wd = wd || d;
                }
                for (;;) {
                    const bool done = top->s_axi_bvalid;
                    In b;
                    b.b_ready = true;
                    clock(b);
                    if (done) break;
                }
            }
#endif
            break;
        case 'R':
#ifdef AVALON
            in.address = it.a;
            in.read = true;
            clock(in);
            clock(idle);
            std::printf("R %u\n", (unsigned)top->csr_readdata);
#else
            for (;;) {
                const bool taken = top->s_axi_arready;
                In r;
                r.address = it.a * 4;
                r.ar_valid = true;
                clock(r);
                if (taken) break;
            }
            for (;;) {
                const bool valid = top->s_axi_rvalid;
                const unsigned data = top->s_axi_rdata;
                In r;
                r.r_ready = true;
                clock(r);
                if (valid) {
                    std::printf("R %u\n", data);
                    break;
                }
            }
#endif
            break;
        default:
            std::fprintf(stderr, "bad item line: %c\n", it.kind);
            return 2;
        }
    }
    for (uint64_t i = 0; i < drain && ends < frames; ++i) clock(idle);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("clocks %llu\n", (unsigned long long)clocks);
    std::printf("irq %llu\n", (unsigned long long)irq_clocks);
    std::printf("seconds %.6f\n", seconds);
    top->final();
    delete top;
    return 0;
}
