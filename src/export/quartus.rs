//! The Quartus project around the Verilog: the SDC timing constraints, the
//! pin map and the `.qpf` and `.qsf` files for the paper's Cyclone V.

use super::verilog::Port;
use anyhow::{Result, bail};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Quartus family of the paper's device.
pub const FAMILY: &str = "Cyclone V";
/// The paper's device.
pub const DEVICE: &str = "5CGXFC7C7F23C8";
/// The default pin map (`synth/pins.toml`).
pub const DEFAULT_PINS: &str = include_str!("../../synth/pins.toml");

/// The SDC file: the clock and its uncertainty; on a board, the stream
/// ports' I/O delays against a virtual clock of the same period (the clock
/// of the logic outside the core). An evaluation project has no I/O paths,
/// every port but the clock being a virtual pin, so it constrains none.
pub fn sdc(ports: &[Port], clock_mhz: f64, evaluation: bool) -> String {
    let period = 1000.0 / clock_mhz;
    let io = period * 0.2;
    let mut s = format!(
        "# harris-hdl timing constraints: {clock_mhz} MHz.\n\
         create_clock -name clock -period {period:.3} [get_ports {{clock}}]\n\
         derive_clock_uncertainty\n"
    );
    if evaluation {
        s += "# Evaluation project: every port but the clock is a virtual pin, so only\n\
              # register-to-register paths exist and no I/O delay applies.\n";
        return s;
    }
    let _ = writeln!(
        s,
        "# Stream ports: timed against a virtual clock of the launching and\n\
         # capturing logic outside the FPGA, 20 % of the period each.\n\
         create_clock -name virt_clock -period {period:.3}"
    );
    for p in ports.iter().filter(|p| p.name != "clock") {
        let cmd = if p.input {
            "set_input_delay"
        } else {
            "set_output_delay"
        };
        let _ = writeln!(
            s,
            "{cmd} -clock virt_clock {io:.3} [get_ports {{{}{}}}]",
            p.name,
            if p.width > 1 { "[*]" } else { "" }
        );
    }
    s
}

/// Where the ports go: a board's pins, or virtual pins (evaluation).
#[derive(Clone, Debug)]
pub struct PinMap {
    pub io_standard: String,
    pub pins: BTreeMap<String, String>,
    pub io_standards: BTreeMap<String, String>,
}

impl PinMap {
    /// Parses a pin map (see `synth/pins.toml`).
    pub fn parse(text: &str, origin: &str) -> Result<Self> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            io_standard: Option<String>,
            #[serde(default)]
            pins: BTreeMap<String, String>,
            #[serde(default)]
            io_standards: BTreeMap<String, String>,
        }
        let raw: Raw = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{origin}: not a pin map: {}", e.message()))?;
        let mut seen: BTreeMap<&str, &str> = BTreeMap::new();
        for (port, pin) in &raw.pins {
            if !is_pin_name(pin) {
                bail!(
                    "{origin}: pin '{}' of {port} is not a pin name (PIN_ and a row and a column, such as PIN_M9)",
                    pin.escape_default()
                );
            }
            if let Some(other) = seen.insert(pin, port) {
                bail!("{origin}: {other} and {port} are both on {pin}");
            }
        }
        for (what, standard) in raw
            .io_standard
            .iter()
            .map(|s| ("io_standard", s))
            .chain(raw.io_standards.iter().map(|(p, s)| (p.as_str(), s)))
        {
            let plain = |c: char| c.is_ascii_alphanumeric() || " .-_".contains(c);
            if standard.is_empty() || !standard.chars().all(plain) {
                bail!(
                    "{origin}: I/O standard '{}' of {what} is not an I/O standard name (such as 3.3-V LVTTL)",
                    standard.escape_default()
                );
            }
        }
        Ok(Self {
            io_standard: raw.io_standard.unwrap_or_else(|| "3.3-V LVTTL".into()),
            pins: raw.pins,
            io_standards: raw.io_standards,
        })
    }

    /// Checks the map against the ports: every named pin exists and, unless
    /// `evaluation`, every port bit has a location (`clock` always).
    pub fn check(&self, ports: &[Port], evaluation: bool, origin: &str) -> Result<()> {
        let bits: Vec<String> = ports.iter().flat_map(Port::bits).collect();
        for name in self.pins.keys().chain(self.io_standards.keys()) {
            if !bits.contains(name) {
                bail!("{origin}: '{name}' is not a port of the top level");
            }
        }
        let needed: Vec<&String> = if evaluation {
            bits.iter().filter(|b| *b == "clock").collect()
        } else {
            bits.iter().collect()
        };
        let missing: Vec<&str> = needed
            .into_iter()
            .filter(|b| !self.pins.contains_key(*b))
            .map(String::as_str)
            .collect();
        if !missing.is_empty() {
            let shown = missing
                .iter()
                .take(4)
                .copied()
                .collect::<Vec<_>>()
                .join(", ");
            let more = if missing.len() > 4 {
                format!(" and {} more", missing.len() - 4)
            } else {
                String::new()
            };
            bail!("{origin}: no location for {shown}{more} (use --evaluation for virtual pins)");
        }
        Ok(())
    }
}

/// A Cyclone V package pin: `PIN_`, one or two row letters and a column
/// number (`PIN_M9`, `PIN_AB22`).
fn is_pin_name(pin: &str) -> bool {
    let Some(rest) = pin.strip_prefix("PIN_") else {
        return false;
    };
    let letters = rest.chars().take_while(char::is_ascii_uppercase).count();
    let digits = &rest[letters..];
    (1..=2).contains(&letters)
        && (1..=3).contains(&digits.len())
        && digits.chars().all(|c| c.is_ascii_digit())
        && !digits.starts_with('0')
}

/// The files of a Quartus project.
pub fn qpf(top: &str) -> String {
    format!("QUARTUS_VERSION = \"20.1\"\nPROJECT_REVISION = \"{top}\"\n")
}

/// The Quartus settings: device, sources, pins, power-analysis input.
pub fn qsf(top: &str, ports: &[Port], pins: &PinMap, evaluation: bool) -> String {
    let mut s = format!(
        "# harris-hdl Quartus settings for {top} ({mode}).\n\
         set_global_assignment -name FAMILY \"{FAMILY}\"\n\
         set_global_assignment -name DEVICE {DEVICE}\n\
         set_global_assignment -name TOP_LEVEL_ENTITY {top}\n\
         set_global_assignment -name VERILOG_FILE {top}.v\n\
         set_global_assignment -name SDC_FILE {top}.sdc\n\
         set_global_assignment -name PROJECT_OUTPUT_DIRECTORY output_files\n\
         set_global_assignment -name NUM_PARALLEL_PROCESSORS ALL\n\
         # Power Analyzer: read the switching activity of a simulation VCD\n\
         # (for example `harris-hdl power --vcd {top}.vcd`).\n\
         set_global_assignment -name POWER_USE_INPUT_FILES ON\n\
         set_global_assignment -name POWER_INPUT_FILE_NAME {top}.vcd -section_id {top}.vcd\n\
         set_global_assignment -name POWER_INPUT_FILE_TYPE VCD -section_id {top}.vcd\n\
         set_instance_assignment -name POWER_READ_INPUT_FILE {top}.vcd -to {top}\n\
         set_global_assignment -name POWER_DEFAULT_INPUT_IO_TOGGLE_RATE \"12.5 %\"\n",
        mode = if evaluation {
            "evaluation: core alone, virtual pins"
        } else {
            "board pins"
        }
    );
    for p in ports {
        for bit in p.bits() {
            // Braces keep Tcl from reading `[0]` as a command.
            let bit = if bit.contains('[') {
                format!("{{{bit}}}")
            } else {
                bit
            };
            if evaluation && p.name != "clock" {
                let _ = writeln!(s, "set_instance_assignment -name VIRTUAL_PIN ON -to {bit}");
                continue;
            }
            let key = bit.trim_matches(|c| c == '{' || c == '}');
            let loc = &pins.pins[key];
            let std = pins.io_standards.get(key).unwrap_or(&pins.io_standard);
            let _ = writeln!(s, "set_location_assignment {loc} -to {bit}");
            let _ = writeln!(
                s,
                "set_instance_assignment -name IO_STANDARD \"{std}\" -to {bit}"
            );
        }
    }
    s
}
