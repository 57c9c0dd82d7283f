//! The Platform Designer component of an Avalon wrapped top
//! (`<top>_hw.tcl`): the clock, the reset, the Avalon-ST Video sink `din`,
//! the Avalon-ST record source `dout`, the Avalon-MM register slave `csr`
//! and the interrupt sender `irq`, each port with its role, width and
//! direction from the generated Verilog.

use super::verilog::Port;
use crate::design::Design;
use crate::stages::csr::AVALON_READ_LATENCY;
use std::fmt::Write as _;

/// The interface and role of a port of an Avalon wrapped top.
fn role(name: &str) -> Option<(&'static str, &'static str)> {
    Some(match name {
        "clock" => ("clock", "clk"),
        "reset" => ("reset", "reset"),
        "din_data" => ("din", "data"),
        "din_valid" => ("din", "valid"),
        "din_ready" => ("din", "ready"),
        "din_startofpacket" => ("din", "startofpacket"),
        "din_endofpacket" => ("din", "endofpacket"),
        "dout_data" => ("dout", "data"),
        "dout_valid" => ("dout", "valid"),
        "dout_ready" => ("dout", "ready"),
        "dout_startofpacket" => ("dout", "startofpacket"),
        "dout_endofpacket" => ("dout", "endofpacket"),
        "csr_address" => ("csr", "address"),
        "csr_write" => ("csr", "write"),
        "csr_writedata" => ("csr", "writedata"),
        "csr_read" => ("csr", "read"),
        "csr_readdata" => ("csr", "readdata"),
        "irq" => ("irq", "irq"),
        _ => return None,
    })
}

/// `<top>_hw.tcl` for the Avalon wrapped top of `design` with `ports`.
pub fn hw_tcl(design: &Design, ports: &[Port]) -> String {
    let top = design.module_name();
    let (w, h) = design.max_size();
    let mut s = format!(
        r#"# Platform Designer component: {label}.
# Put this file beside {top}.v in a folder on the IP search path (or in the
# project folder); the component then appears under "harris-hdl".
package require -exact qsys 16.1

set_module_property NAME {top}
set_module_property VERSION 1.0
set_module_property DISPLAY_NAME "Harris corner detector ({arch}, up to {w}x{h})"
set_module_property DESCRIPTION "Stream-based Harris corner detector: Avalon-ST Video in (8-bit gray, one pixel per clock), corner records out, Avalon-MM registers"
set_module_property GROUP "harris-hdl"
set_module_property AUTHOR "harris-hdl"
set_module_property INSTANTIATE_IN_SYSTEM_MODULE true
set_module_property EDITABLE false
set_module_property REPORT_TO_TALKBACK false
set_module_property ALLOW_GREYBOX_GENERATION false

add_fileset QUARTUS_SYNTH QUARTUS_SYNTH "" ""
set_fileset_property QUARTUS_SYNTH TOP_LEVEL {top}
add_fileset_file {top}.v VERILOG PATH {top}.v TOP_LEVEL_FILE
add_fileset SIM_VERILOG SIM_VERILOG "" ""
set_fileset_property SIM_VERILOG TOP_LEVEL {top}
add_fileset_file {top}.v VERILOG PATH {top}.v

add_interface clock clock end
set_interface_property clock clockRate 0

add_interface reset reset end
set_interface_property reset associatedClock clock
set_interface_property reset synchronousEdges BOTH

add_interface din avalon_streaming end
set_interface_property din associatedClock clock
set_interface_property din associatedReset reset
set_interface_property din dataBitsPerSymbol 8
set_interface_property din symbolsPerBeat 1
set_interface_property din maxChannel 0
set_interface_property din readyLatency 1

add_interface dout avalon_streaming start
set_interface_property dout associatedClock clock
set_interface_property dout associatedReset reset
set_interface_property dout dataBitsPerSymbol 96
set_interface_property dout symbolsPerBeat 1
set_interface_property dout maxChannel 0
set_interface_property dout readyLatency 0

add_interface csr avalon end
set_interface_property csr addressUnits WORDS
set_interface_property csr associatedClock clock
set_interface_property csr associatedReset reset
set_interface_property csr readLatency {AVALON_READ_LATENCY}
set_interface_property csr readWaitTime 0
set_interface_property csr writeWaitTime 0
set_interface_property csr maximumPendingReadTransactions 0

add_interface irq interrupt end
set_interface_property irq associatedAddressablePoint csr
set_interface_property irq associatedClock clock
set_interface_property irq associatedReset reset

"#,
        label = design.label(),
        arch = design.arch().name(),
    );
    for p in ports {
        if let Some((interface, r)) = role(&p.name) {
            let dir = if p.input { "Input" } else { "Output" };
            let _ = writeln!(
                s,
                "add_interface_port {interface} {} {r} {dir} {}",
                p.name, p.width
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_port_of_an_avalon_top_has_a_role() {
        let design = Design::with_size(crate::design::Arch::Proposed, 40, 30)
            .unwrap()
            .with_interface(crate::design::Interface::Avalon);
        let v = super::super::verilog::verilog(&design);
        let ports = super::super::verilog::ports(&v, design.module_name());
        assert_eq!(ports.len(), 18, "{ports:?}");
        for p in &ports {
            assert!(role(&p.name).is_some(), "{} has no role", p.name);
        }
    }
}
