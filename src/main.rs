use harris_hdl::{model, sim, top::HarrisConventional};
fn main() {
    let img = model::Image::from_fn(64, 48, |x, y| if (x / 8 + y / 8) % 2 == 0 { 30 } else { 220 });
    let want = model::detect(&img, 1000);
    let t0 = std::time::Instant::now();
    let got = sim::detect_frames(HarrisConventional::new(64, 48).unwrap(), &[&img, &img], 1000, |_| {}).unwrap();
    let dt = t0.elapsed().as_secs_f64();
    println!("model {} corners, rtl {} / {}; equal {} {}; {:.0} clocks/s", want.len(), got[0].len(), got[1].len(), got[0] == want, got[1] == want, 2.0*64.0*48.0/dt);
    if got[0] != want { println!("{:?}\n{:?}", &want[..want.len().min(5)], &got[0][..got[0].len().min(5)]); }
}
