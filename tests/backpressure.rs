//! Back-pressure: the event sink stalls, the core lowers `pixel_ready`
//! early enough that no record is lost, and the records are exactly the
//! model's on the native simulation and in Verilator.

mod common;

use common::{fixture, random_image};
use harris_hdl::design::{Arch, Design};
use harris_hdl::engine::{self, Engine};
use harris_hdl::model::Image;
use harris_hdl::sim::{self, Driver, Rng, Traffic};
use harris_hdl::top::{StreamIn, Top};

#[test]
fn a_stalling_sink_loses_no_record_on_any_engine() {
    let camera = fixture("camera-160x120.png");
    let noise = fixture("noise.png");
    let small = random_image(23, 17, 4, 0);
    let frames = [&camera, &noise, &small, &noise];
    for arch in Arch::ALL {
        let design = Design::with_size(arch, 160, 120).unwrap();
        // T = 0: every local maximum is a corner, records come in bursts.
        for (t, backpressure) in [(0, 0.9), (1_000_000, 0.5)] {
            let want = engine::run(Engine::Model, &design, &frames, t, &mut |_| {}).unwrap();
            let traffic = Traffic {
                gaps: 0.2,
                backpressure,
                seed: 9,
            };
            for e in [Engine::Rtl, Engine::Verilator] {
                let got =
                    engine::run_with_traffic(e, &design, &frames, t, traffic, &mut |_| {}).unwrap();
                assert_eq!(got.frames, want.frames, "{arch:?} {e:?} T = {t}");
            }
        }
    }
}

#[test]
fn pixel_ready_falls_while_the_sink_stalls_and_the_pixels_wait() {
    // Noise at T = 0 gives a corner for about one pixel in twenty: a sink
    // that takes one clock in fifty cannot keep up, the FIFO fills, and the core
    // must hold its input. The run takes longer than the pixels but gives
    // the same records.
    let img = random_image(40, 30, 7, 0);
    let frames: Vec<&Image> = vec![&img, &img];
    let design = Design::with_size(Arch::Proposed, 40, 30).unwrap();
    let want = engine::run(Engine::Model, &design, &frames, 0, &mut |_| {}).unwrap();
    let corners: usize = want.frames.iter().map(|f| f.corners.len()).sum();
    assert!(corners > 80, "{corners} corners");
    // A loop of its own (not sim::run_with_sink): present each pixel only
    // after a clock with pixel_ready high, count the clocks it waited, and
    // collect the records taken (shown, and the sink ready in that clock).
    let mut driver = Driver::new(Top::new(&design));
    let mut rng = Rng::new(3);
    let (mut ready, mut held, mut corners_seen, mut ends) = (true, 0, 0, 0);
    let mut shown = driver.step(&StreamIn::default());
    let mut step = |driver: &mut Driver<Top>, inp: StreamIn, rng: &mut Rng| {
        let sink_stall = rng.chance(0.98);
        if !sink_stall {
            corners_seen += usize::from(shown.corner_valid);
            ends += usize::from(shown.frame_done);
        }
        shown = driver.step(&StreamIn { sink_stall, ..inp });
        shown.pixel_ready
    };
    for inp in sim::frame_inputs(&frames, 0, || false) {
        while !ready {
            held += 1;
            let idle = StreamIn {
                pixel_valid: false,
                sof: false,
                ..inp
            };
            ready = step(&mut driver, idle, &mut rng);
        }
        ready = step(&mut driver, inp, &mut rng);
    }
    for _ in 0..100_000 {
        step(&mut driver, StreamIn::default(), &mut rng);
    }
    assert_eq!((corners_seen, ends), (corners, 2));
    assert!(held > 1000, "the source waited {held} clocks");
}
