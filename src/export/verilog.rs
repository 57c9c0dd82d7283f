//! The Verilog of a design, and the ports of a generated module.

use crate::design::{Design, Interface, RowBuffers};
use crate::stages::ram::STYLE_MARK;
use crate::top::{Top, video::Wrapped};
use rust_hdl::prelude::*;

/// The Verilog of a design's top level, its module named
/// [`Design::module_name`], its row buffers in block RAM or in registers
/// ([`Design::row_buffers`]: the `ramstyle` attribute that Quartus and
/// yosys both follow).
pub fn verilog(design: &Design) -> String {
    let text = if design.interface() == Interface::Raw {
        let mut top = Top::new(design);
        top.connect_all();
        generate_verilog(&top)
    } else {
        let mut top = Wrapped::new(design);
        top.connect_all();
        generate_verilog(&top)
    };
    let name = design.module_name();
    // The register build: binary addresses (see `stages::ram`) and the
    // attribute that builds the memories from registers.
    let (define, style) = match design.row_buffers() {
        RowBuffers::Bram => ("", ""),
        RowBuffers::Registers => (
            "`define HARRIS_HDL_ROW_REGISTERS\n",
            "(* ramstyle = \"logic\", mem2reg *) ",
        ),
    };
    format!("{define}{text}")
        .replace(STYLE_MARK, style)
        .replace("module top(", &format!("module {name}("))
        .replace("endmodule // top\n", &format!("endmodule // {name}\n"))
        .replace("top$", &format!("{name}$"))
}

/// A port of a top level.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Port {
    pub name: String,
    pub input: bool,
    pub width: usize,
}

impl Port {
    /// The names of its bits as Quartus writes them (`pixel[3]`).
    pub fn bits(&self) -> Vec<String> {
        if self.width == 1 {
            vec![self.name.clone()]
        } else {
            (0..self.width)
                .map(|i| format!("{}[{i}]", self.name))
                .collect()
        }
    }
}

/// The ports of the top module of `verilog`, in declaration order.
pub fn ports(verilog: &str, module: &str) -> Vec<Port> {
    let start = verilog.find(&format!("module {module}(")).unwrap_or(0);
    let body = &verilog[start..];
    let end = body.find("endmodule").unwrap_or(body.len());
    body[..end]
        .lines()
        .filter_map(|l| {
            let l = l.trim().strip_suffix(';')?;
            let mut words = l.split_whitespace();
            let dir = words.next()?;
            if dir != "input" && dir != "output" {
                return None;
            }
            let rest: Vec<&str> = words.skip(1).collect();
            let (width, name) = match rest.as_slice() {
                [name] => (1, *name),
                [range, name] => {
                    let msb: usize = range
                        .trim_start_matches('[')
                        .split(':')
                        .next()?
                        .parse()
                        .ok()?;
                    (msb + 1, *name)
                }
                _ => return None,
            };
            Some(Port {
                name: name.to_string(),
                input: dir == "input",
                width,
            })
        })
        .collect()
}
