//! The report's PNG plots, drawn with plotters into memory.

use super::policy_label;
use crate::design::{Arch, Fraction, Mode};
use crate::eval::{Policy, Set, SetResult, SweepPoint};
use crate::power::ArchPower;
use anyhow::{Context, Result};
use plotters::prelude::*;

const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");
const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
];

/// Draws into an RGB buffer of `size` and encodes it as PNG.
fn png(
    size: (u32, u32),
    draw: impl FnOnce(DrawingArea<BitMapBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<Vec<u8>> {
    // Registering the same font again is harmless; the first call wins.
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let mut buf = vec![255u8; (size.0 * size.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
        draw(root)?;
    }
    let img = image::RgbImage::from_raw(size.0, size.1, buf).context("plot buffer")?;
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)?;
    Ok(out)
}

fn plot_err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow::anyhow!("cannot draw the plot: {e:?}")
}

/// A chart with two `f64` axes, drawn into a PNG buffer.
type Chart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A labelled line through `pts` with a dot at each point.
fn line(chart: &mut Chart, pts: &[(f64, f64)], color: RGBColor, label: &str) -> Result<()> {
    chart
        .draw_series(LineSeries::new(pts.to_vec(), color.stroke_width(2)))
        .map_err(plot_err)?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    chart
        .draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))
        .map_err(plot_err)?;
    Ok(())
}

/// The legend of the lines, at `position`.
fn legend<'b>(chart: &mut Chart<'b, 'b>, position: SeriesLabelPosition) -> Result<()> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(plot_err)
}

/// Repeatability against image index, one panel per set, three lines.
pub fn repeatability_plot(results: &[SetResult], policy: Policy) -> Result<Vec<u8>> {
    let rs: Vec<&SetResult> = results.iter().filter(|r| r.policy == policy).collect();
    let cols = rs.len().clamp(1, 2);
    let rows = rs.len().div_ceil(cols).max(1);
    png((560 * cols as u32, 400 * rows as u32), |root| {
        root.fill(&WHITE).map_err(plot_err)?;
        let panels = root.split_evenly((rows, cols));
        for (r, area) in rs.iter().zip(panels.iter()) {
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("{}: {}", r.set, policy_label(policy)),
                    ("sans-serif", 18),
                )
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(48)
                .build_cartesian_2d(1.8f64..6.2, 0f64..1.0)
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .x_desc("image (pair img1 - imgN)")
                .y_desc("repeatability r")
                .x_labels(5)
                .x_label_formatter(&|x| format!("{x:.0}"))
                .draw()
                .map_err(plot_err)?;
            for (a, name) in crate::eval::ACCURACY.map(Arch::name).iter().enumerate() {
                let color = COLORS[a];
                let pts: Vec<(f64, f64)> = r.repeatability[a]
                    .iter()
                    .enumerate()
                    .map(|(i, rep)| (i as f64 + 2.0, rep.r))
                    .collect();
                // A small sideways shift keeps equal lines apart.
                let dx = (a as f64 - 1.0) * 0.04;
                let shifted: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| (x + dx, y)).collect();
                line(&mut chart, &shifted, color, name)?;
            }
            legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
        }
        root.present().map_err(plot_err)
    })
}

/// img1 of a set with its pruned centres (steady state, paper mode) tinted
/// blue; the centres that go on to the later stages keep their gray.
pub fn pruning_map(set: &Set, t: u32, fraction: Fraction) -> Result<Vec<u8>> {
    let img = &set.images[0];
    let frames = crate::model::proposed::detect_stream(&[img, img], t, Mode::Paper, fraction);
    let nc = &frames[1].nc;
    let rgb = image::RgbImage::from_fn(img.width as u32, img.height as u32, |x, y| {
        let (x, y) = (x as usize, y as usize);
        let v = img.at(x, y) as u32;
        let centre = x >= 2 && y >= 2 && x < img.width - 2 && y < img.height - 2;
        if centre && nc.at(x, y) {
            image::Rgb([
                (v * 2 / 5) as u8,
                (v * 2 / 5) as u8,
                (100 + v * 3 / 5) as u8,
            ])
        } else {
            image::Rgb([v as u8; 3])
        }
    });
    let mut out = Vec::new();
    rgb.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)?;
    Ok(out)
}

/// Grouped bars: `groups` along x, one bar per architecture in each.
fn bars(
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    title: &str,
    y_desc: &str,
    groups: &[String],
    values: &[[f64; 4]],
) -> Result<()> {
    let top = values
        .iter()
        .flatten()
        .copied()
        .fold(0.0, f64::max)
        .max(1e-9)
        * 1.45; // headroom for the legend above the bars
    let n = groups.len() as f64;
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(60)
        .y_label_area_size(56)
        .build_cartesian_2d(0f64..n, 0f64..top)
        .map_err(plot_err)?;
    let names = groups.to_vec();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .y_desc(y_desc)
        .x_labels(groups.len() * 2 + 1)
        .x_label_formatter(&move |x| {
            let i = x.floor() as usize;
            if (x - i as f64 - 0.5).abs() < 0.26 {
                names.get(i).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .x_label_style(("sans-serif", 12))
        .draw()
        .map_err(plot_err)?;
    for (a, name) in Arch::ALL.map(Arch::name).iter().enumerate() {
        let color = COLORS[a];
        chart
            .draw_series(values.iter().enumerate().map(|(g, v)| {
                let x0 = g as f64 + 0.1 + a as f64 * 0.2;
                Rectangle::new([(x0, 0.0), (x0 + 0.18, v[a])], color.filled())
            }))
            .map_err(plot_err)?
            .label(*name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(plot_err)
}

fn arch_values(results: &[ArchPower], f: impl Fn(&ArchPower) -> Option<f64>) -> [f64; 4] {
    Arch::ALL.map(Arch::name).map(|a| {
        results
            .iter()
            .find(|r| r.arch == a)
            .and_then(&f)
            .unwrap_or(0.0)
    })
}

/// Total power per set and architecture: RTL and gate level side by side.
pub fn power_plot(power: &[(String, Vec<ArchPower>)], clock_mhz: f64) -> Result<Vec<u8>> {
    let groups: Vec<String> = power.iter().map(|(s, _)| s.clone()).collect();
    let rtl: Vec<[f64; 4]> = power
        .iter()
        .map(|(_, r)| arch_values(r, |p| p.rtl.as_ref().map(|x| x.total_mw)))
        .collect();
    let gate: Vec<[f64; 4]> = power
        .iter()
        .map(|(_, r)| arch_values(r, |p| p.gate.as_ref().map(|x| x.total_mw)))
        .collect();
    png((1120, 420), |root| {
        root.fill(&WHITE).map_err(plot_err)?;
        let (l, r) = root.split_horizontally(560);
        bars(
            &l,
            &format!("RTL estimate, img1, {clock_mhz} MHz"),
            "mW",
            &groups,
            &rtl,
        )?;
        bars(
            &r,
            &format!("gate-level estimate, img1, {clock_mhz} MHz"),
            "mW",
            &groups,
            &gate,
        )?;
        root.present().map_err(plot_err)
    })
}

/// Per-stage power of one set's img1, one bar per architecture: the
/// gate-level estimate where it was made, else the RTL one.
pub fn stage_plot(set: &str, results: &[ArchPower]) -> Result<Vec<u8>> {
    let gate = results.iter().any(|r| r.gate.is_some());
    let stage_mw = |p: &ArchPower| -> Vec<(&'static str, f64)> {
        if gate {
            p.gate
                .iter()
                .flat_map(|g| g.stages.iter().map(|(k, s)| (*k, s.mw)))
                .collect()
        } else {
            p.rtl
                .iter()
                .flat_map(|r| r.stages.iter().map(|(k, s)| (*k, s.mw)))
                .collect()
        }
    };
    let stages: Vec<&str> = results
        .iter()
        .flat_map(|r| {
            stage_mw(r)
                .into_iter()
                .filter(|(_, mw)| *mw > 0.001)
                .map(|(k, _)| k)
        })
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    let values: Vec<[f64; 4]> = stages
        .iter()
        .map(|st| {
            arch_values(results, |p| {
                stage_mw(p)
                    .into_iter()
                    .find(|(k, _)| k == st)
                    .map(|(_, mw)| mw)
            })
        })
        .collect();
    let labels: Vec<String> = stages
        .iter()
        .map(|s| s.replace("row buffers and window", "rows+window"))
        .collect();
    let level = if gate { "gate-level" } else { "RTL" };
    png((1120, 440), |root| {
        root.fill(&WHITE).map_err(plot_err)?;
        bars(
            &root,
            &format!("{set} img1: {level} power per stage"),
            "mW",
            &labels,
            &values,
        )?;
        root.present().map_err(plot_err)
    })
}

/// A panel of the sweep plot: its title and the value it shows.
type Panel = (&'static str, fn(&SweepPoint) -> Option<f64>);

/// The prune-fraction sweep: power saving of the proposed and gated
/// architectures and mean repeatability change against the fraction, one
/// line per set.
pub fn sweep_plot(points: &[SweepPoint]) -> Result<Vec<u8>> {
    let mut sets: Vec<&str> = Vec::new();
    for p in points {
        if !sets.contains(&p.set.as_str()) {
            sets.push(&p.set);
        }
    }
    let f_max = points.iter().map(|p| p.fraction).fold(0.0, f64::max) * 1.1;
    let panels: [Panel; 3] = [
        ("power saving, proposed (%)", |p| {
            p.saving_percent.map(|v| v[0])
        }),
        ("power saving, gated (%)", |p| {
            p.saving_percent.map(|v| v[2])
        }),
        ("mean abs(dr), proposed", |p| Some(p.delta_mean)),
    ];
    png((1500, 420), |root| {
        root.fill(&WHITE).map_err(plot_err)?;
        for (area, (desc, value)) in root.split_evenly((1, 3)).iter().zip(panels) {
            let values: Vec<f64> = points.iter().filter_map(value).collect();
            let top = values.iter().copied().fold(0.0, f64::max).max(1e-6) * 1.2;
            let bottom = values.iter().copied().fold(0.0, f64::min).min(0.0) * 1.2;
            let mut chart = ChartBuilder::on(area)
                .caption(desc, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(56)
                .build_cartesian_2d(0f64..f_max.max(1e-3), bottom..top)
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .x_desc("prune fraction F")
                .y_desc(desc)
                .draw()
                .map_err(plot_err)?;
            for (k, set) in sets.iter().enumerate() {
                let color = COLORS[k % COLORS.len()];
                let pts: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|p| p.set == *set)
                    .filter_map(|p| value(p).map(|v| (p.fraction, v)))
                    .collect();
                line(&mut chart, &pts, color, set)?;
            }
            legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        }
        root.present().map_err(plot_err)
    })
}
