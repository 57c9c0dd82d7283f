//! Criterion benchmarks of the model on a 640 x 480 frame: every stage of
//! the reference model, the whole reference model, and the fast model of
//! each architecture. `cargo bench`; they measure, they never fail.

use criterion::{Criterion, criterion_group, criterion_main};
use harris_hdl::bench::bench_image;
use harris_hdl::design::{Fraction, Mode};
use harris_hdl::model::{self, fast};
use std::hint::black_box;

const T: u32 = 1_000_000;

fn stages(c: &mut Criterion) {
    let img = bench_image(640, 480).unwrap();
    let (ix, iy) = model::gradients(&img);
    let products = model::products(&ix, &iy);
    let smoothed = model::smoothing(&products);
    let r = model::responses(&smoothed);
    let s = model::scores(&r, T);
    let mut g = c.benchmark_group("reference stages 640x480");
    g.bench_function("gradient", |b| b.iter(|| model::gradients(black_box(&img))));
    g.bench_function("product", |b| {
        b.iter(|| model::products(black_box(&ix), black_box(&iy)))
    });
    g.bench_function("smoothing", |b| {
        b.iter(|| model::smoothing(black_box(&products)))
    });
    g.bench_function("response", |b| {
        b.iter(|| model::responses(black_box(&smoothed)))
    });
    g.bench_function("threshold", |b| b.iter(|| model::scores(black_box(&r), T)));
    g.bench_function("nms", |b| b.iter(|| model::suppress(black_box(&s))));
    g.finish();
}

fn whole(c: &mut Criterion) {
    let img = bench_image(640, 480).unwrap();
    let m_prev = fast::detect_stream(&[&img], T, Mode::Paper, Fraction::default())[0]
        .pruning
        .unwrap()
        .frame_max;
    let mut g = c.benchmark_group("whole model 640x480");
    g.bench_function("reference conventional", |b| {
        b.iter(|| model::detect(black_box(&img), T))
    });
    let mut ws = fast::Workspace::default();
    g.bench_function("fast conventional", |b| {
        b.iter(|| fast::detect_frame(black_box(&img), T, None, &mut ws))
    });
    for (name, mode) in [
        ("fast proposed", Mode::Paper),
        ("fast proposed-exact", Mode::Exact),
    ] {
        let prune = Some(fast::Prune {
            mode,
            fraction: Fraction::default(),
            m_prev,
        });
        g.bench_function(name, |b| {
            b.iter(|| fast::detect_frame(black_box(&img), T, prune, &mut ws))
        });
    }
    g.finish();
}

criterion_group!(benches, stages, whole);
criterion_main!(benches);
