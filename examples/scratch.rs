use harris_hdl::model::proposed::*;
use harris_hdl::top::*;
use rust_hdl::prelude::*;
fn main() {
    let mut c = HarrisConventional::new(32, 24).unwrap();
    c.connect_all();
    std::fs::write("/tmp/vt/conv.v", generate_verilog(&c)).unwrap();
    let mut p = HarrisProposed::new(32, 24, Mode::Exact, Fraction::default()).unwrap();
    p.connect_all();
    std::fs::write("/tmp/vt/prop.v", generate_verilog(&p)).unwrap();
}
