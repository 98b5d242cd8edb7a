//! `tankdyn rollover`: static rollover thresholds of the 5-axle tractor-tank-semitrailer
//! against fill for a list of tanks, both load modes, the equivalent rigid cargo and the
//! SAE J2180 tilt table (thesis 3.3-3.5, Figures 3.9-3.14 families); response histories;
//! relative gains of the optimal tanks over the conventional ones (in place of the lost
//! Tables 3.4-3.5).
#![forbid(unsafe_code)]

use std::fmt::Write as _;
use std::io::Write;
use std::path::PathBuf;
use tankdyn::geometry::{catalog, Section};
use tankdyn::plot::{line_chart, panels, Panel, Series};
use tankdyn::rollover::{self, build_compartments, cleanbore, options, solve, tilt, CargoModel, Loading, LoadMode, RollPlaneModel, RolloverResult, VehicleParams};

#[derive(clap::Args)]
pub struct RolloverArgs {
    /// Comma-separated catalogue names (first column of data/tank_catalog.csv)
    #[arg(long, default_value = "circular,modified_oval,OPT1,OPT2", value_delimiter = ',')]
    pub shapes: Vec<String>,
    /// Fill ratios start:end:step (fill volume ratio beta)
    #[arg(long, default_value = "0.3:1.0:0.05")]
    pub fills: String,
    /// Fills at which the whole response history is written (CSV + PNG)
    #[arg(long, default_value = "0.5,0.8", value_delimiter = ',')]
    pub history_fills: Vec<f64>,
    /// Vehicle parameter file (TOML, layout of data/vehicle_static.toml); default: built in
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// Output directory
    #[arg(long, default_value = "out/rollover")]
    pub out: PathBuf,
}

fn parse_fills(s: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let num = |t: &str| t.trim().parse::<f64>().map_err(|e| format!("--fills: {t:?} is not a number ({e})"));
    let (a, b, h) = match parts.as_slice() {
        [a, b, h] => (num(a)?, num(b)?, num(h)?),
        [a] => (num(a)?, num(a)?, 1.0),
        _ => return Err(format!("--fills {s:?}: expected start:end:step")),
    };
    if !(a > 0.0 && b <= 1.0 && a <= b && h > 0.0) {
        return Err(format!("--fills {s:?}: need 0 < start <= end <= 1 and step > 0"));
    }
    let n = ((b - a) / h + 1e-9).floor() as usize;
    Ok((0..=n).map(|k| ((a + h * k as f64) * 1e9).round() / 1e9).collect())
}

struct Row {
    shape: String,
    fill: f64,
    mode: LoadMode,
    liquid: RolloverResult,
    rigid: f64,
    tilt: f64,
}

fn mode_name(m: LoadMode) -> &'static str {
    match m {
        LoadMode::VariableLoad => "variable",
        LoadMode::ConstantLoad => "constant",
    }
}

fn model(p: &VehicleParams, s: &Section, fill: f64, mode: LoadMode, cargo: CargoModel) -> Result<RollPlaneModel, rollover::RolloverError> {
    RollPlaneModel::new(p, build_compartments(p, s, &cleanbore(p, fill), mode, cargo)?)
}

fn write_history(path: &std::path::Path, r: &RolloverResult) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut head = String::from("trailer_roll_deg,lateral_accel_g,theta_s1_deg,theta_s2_deg,theta_s3_deg,theta_u1_deg,theta_u2_deg,theta_u3_deg");
    if let Some(p0) = r.history.first() {
        for (i, pos) in p0.tire_positions.iter().enumerate() {
            for y in pos {
                write!(head, ",tire_load_axle{}_y{:+.3}_N", i + 1, y).ok();
            }
        }
        for i in 0..3 {
            write!(head, ",ltr_axle{}", i + 1).ok();
        }
        for i in 0..3 {
            write!(head, ",spring_left_axle{0}_N,spring_right_axle{0}_N", i + 1).ok();
        }
        for k in 0..p0.cargo_cg.len() {
            write!(head, ",cargo{}_cg_y_m,cargo{}_cg_z_m", k + 1, k + 1).ok();
        }
    }
    head.push_str(",frame_torque_Nm,fifth_wheel_torque_Nm,lift_off");
    writeln!(f, "{head}")?;
    for p in &r.history {
        let mut line = format!("{:.6},{:.6}", p.trailer_roll.to_degrees(), p.lateral_accel_g);
        for v in p.sprung_roll.iter().chain(&p.unsprung_roll) {
            write!(line, ",{:.6}", v.to_degrees()).ok();
        }
        for v in p.tire_loads.iter().flatten() {
            write!(line, ",{v:.3}").ok();
        }
        for v in &p.load_transfer_ratio {
            write!(line, ",{v:.6}").ok();
        }
        for v in p.spring_forces.iter().flatten() {
            write!(line, ",{v:.3}").ok();
        }
        for c in &p.cargo_cg {
            write!(line, ",{:.6},{:.6}", c.y, c.z).ok();
        }
        write!(line, ",{:.3},{:.3},{}", p.frame_torque, p.fifth_wheel_torque, p.lift_off.map_or(String::new(), |(a, t)| format!("axle{} tire{}", a + 1, t + 1))).ok();
        writeln!(f, "{line}")?;
    }
    f.flush()
}

fn history_plot(path: &std::path::Path, title: &str, r: &RolloverResult) -> Result<(), tankdyn::plot::PlotError> {
    let h = &r.history;
    let ser = |label: &str, f: &dyn Fn(&rollover::ResponsePoint) -> (f64, f64)| Series::new(label, h.iter().map(f).collect());
    let mut tires = Vec::new();
    for (i, name) in ["tractor front", "tractor rear", "trailer"].iter().enumerate() {
        for (j, y) in h[0].tire_positions[i].iter().enumerate() {
            tires.push(ser(&format!("{name} y={y:+.2}"), &|p| (p.lateral_accel_g, p.tire_loads[i][j] / 1000.0)));
        }
    }
    let p = vec![
        Panel { title: "lateral acceleration vs trailer roll".into(), x_label: "trailer sprung roll (deg)".into(), y_label: "a_y (g)".into(), series: vec![ser("a_y", &|p| (p.trailer_roll.to_degrees(), p.lateral_accel_g))] },
        Panel {
            title: "roll angles".into(),
            x_label: "a_y (g)".into(),
            y_label: "roll (deg)".into(),
            series: vec![
                ser("sprung 1", &|p| (p.lateral_accel_g, p.sprung_roll[0].to_degrees())),
                ser("sprung 2", &|p| (p.lateral_accel_g, p.sprung_roll[1].to_degrees())),
                ser("sprung 3 (trailer)", &|p| (p.lateral_accel_g, p.sprung_roll[2].to_degrees())),
                ser("unsprung 1", &|p| (p.lateral_accel_g, p.unsprung_roll[0].to_degrees())),
                ser("unsprung 2", &|p| (p.lateral_accel_g, p.unsprung_roll[1].to_degrees())),
                ser("unsprung 3", &|p| (p.lateral_accel_g, p.unsprung_roll[2].to_degrees())),
            ],
        },
        Panel { title: "tire loads".into(), x_label: "a_y (g)".into(), y_label: "load (kN)".into(), series: tires },
        Panel {
            title: "load transfer ratio".into(),
            x_label: "a_y (g)".into(),
            y_label: "LTR".into(),
            series: (0..3).map(|i| ser(&format!("axle {}", i + 1), &|p| (p.lateral_accel_g, p.load_transfer_ratio[i]))).collect(),
        },
        Panel {
            title: "cargo c.g. (tank frame)".into(),
            x_label: "a_y (g)".into(),
            y_label: "m".into(),
            series: vec![ser("y", &|p| (p.lateral_accel_g, p.cargo_cg[0].y)), ser("z", &|p| (p.lateral_accel_g, p.cargo_cg[0].z))],
        },
    ];
    panels(path, title, &p, 3)
}

fn is_conventional(name: &str) -> bool {
    matches!(name.to_ascii_lowercase().as_str(), "circular" | "modified_oval" | "elliptic" | "modified_square")
}

pub fn run(a: RolloverArgs) -> Result<(), Box<dyn std::error::Error>> {
    let fills = parse_fills(&a.fills)?;
    let params = match &a.vehicle {
        Some(p) => VehicleParams::load(p)?,
        None => VehicleParams::default(),
    };
    std::fs::create_dir_all(&a.out)?;
    let sections: Vec<(String, Section)> = a.shapes.iter().map(|n| Ok((n.clone(), catalog::section(n)?))).collect::<Result<_, tankdyn::geometry::GeometryError>>()?;
    let mut rows = Vec::new();
    for (name, s) in &sections {
        for mode in [LoadMode::VariableLoad, LoadMode::ConstantLoad] {
            for &fill in &fills {
                let m = model(&params, s, fill, mode, CargoModel::Liquid)?;
                let o = options(&params, Loading::SteadyTurn);
                let liquid = solve(&m, &o)?;
                let tilt = tilt::tilt_table(&m, &o)?.threshold_g;
                let rigid = solve(&model(&params, s, fill, mode, CargoModel::EquivalentRigid)?, &o)?.threshold_g;
                rows.push(Row { shape: name.clone(), fill, mode, liquid, rigid, tilt });
            }
            for &fill in &a.history_fills {
                let r = solve(&model(&params, s, fill, mode, CargoModel::Liquid)?, &options(&params, Loading::SteadyTurn))?;
                let stem = format!("history_{name}_{}_{fill}", mode_name(mode));
                write_history(&a.out.join(format!("{stem}.csv")), &r)?;
                history_plot(&a.out.join(format!("{stem}.png")), &format!("{name}, fill {fill}, {} cargo load: threshold {:.3} g", mode_name(mode), r.threshold_g), &r)?;
            }
        }
    }
    // thresholds table
    let csv_path = a.out.join("thresholds.csv");
    let mut csv = std::io::BufWriter::new(std::fs::File::create(&csv_path)?);
    writeln!(csv, "shape,fill,load_mode,threshold_liquid_g,threshold_rigid_g,threshold_tilt_table_g,trailer_roll_at_threshold_deg,termination,first_lift_off")?;
    for r in &rows {
        let first = r.liquid.lift_offs.first().map_or(String::new(), |l| format!("axle{} tire{} at {:.4} g", l.0 + 1, l.1 + 1, l.2));
        writeln!(csv, "{},{},{},{:.6},{:.6},{:.6},{:.4},{:?},{}", r.shape, r.fill, mode_name(r.mode), r.liquid.threshold_g, r.rigid, r.tilt, r.liquid.threshold_trailer_roll.to_degrees(), r.liquid.termination, first)?;
    }
    csv.flush()?;
    println!("wrote {}", csv_path.display());
    // Figures 3.9 (variable load) and 3.10-3.11 (constant load) families
    let curve = |shape: &str, mode: LoadMode, f: &dyn Fn(&Row) -> f64| -> Vec<(f64, f64)> {
        rows.iter().filter(|r| r.shape == shape && r.mode == mode).map(|r| (r.fill, f(r))).collect()
    };
    for (mode, file, title) in [
        (LoadMode::VariableLoad, "fig3_9_thresholds_variable_load.png", "Rollover threshold vs fill, variable cargo load (cf. thesis Fig. 3.9)"),
        (LoadMode::ConstantLoad, "fig3_10_thresholds_constant_load.png", "Rollover threshold vs fill, constant cargo load (cf. thesis Fig. 3.10)"),
    ] {
        let series: Vec<Series> = sections.iter().map(|(n, _)| Series::new(n.clone(), curve(n, mode, &|r| r.liquid.threshold_g))).collect();
        let path = a.out.join(file);
        line_chart(&path, title, "fill volume ratio", "rollover threshold (g)", &series)?;
        println!("wrote {}", path.display());
    }
    let mut cmp = Vec::new();
    for (n, _) in &sections {
        for mode in [LoadMode::VariableLoad, LoadMode::ConstantLoad] {
            cmp.push(Panel {
                title: format!("{n}, {} cargo load", mode_name(mode)),
                x_label: "fill volume ratio".into(),
                y_label: "threshold (g)".into(),
                series: vec![
                    Series::new("liquid", curve(n, mode, &|r| r.liquid.threshold_g)),
                    Series::new("equivalent rigid", curve(n, mode, &|r| r.rigid)),
                    Series::new("tilt table (liquid)", curve(n, mode, &|r| r.tilt)),
                ],
            });
        }
    }
    let path = a.out.join("fig3_11_liquid_vs_rigid_and_tilt.png");
    panels(&path, "Liquid vs equivalent rigid cargo and SAE J2180 tilt table", &cmp, 2)?;
    println!("wrote {}", path.display());
    // relative gains of the optimal tanks over the conventional ones per fill range
    let ranges = [(0.3, 0.5), (0.5, 0.7), (0.7, 0.9), (0.9, 1.0)];
    let mut md = String::from("| optimal | conventional | load mode | fill range | mean gain % | min % | max % |\n|---|---|---|---|---|---|---|\n");
    let gains_path = a.out.join("gains.csv");
    let mut gcsv = std::io::BufWriter::new(std::fs::File::create(&gains_path)?);
    writeln!(gcsv, "optimal,conventional,load_mode,fill_from,fill_to,mean_gain_percent,min_gain_percent,max_gain_percent,points")?;
    for (opt, _) in sections.iter().filter(|(n, _)| !is_conventional(n)) {
        for (conv, _) in sections.iter().filter(|(n, _)| is_conventional(n)) {
            for mode in [LoadMode::VariableLoad, LoadMode::ConstantLoad] {
                for &(lo, hi) in &ranges {
                    let g: Vec<f64> = rows.iter().filter(|r| r.shape == *opt && r.mode == mode && r.fill >= lo - 1e-9 && r.fill <= hi + 1e-9).filter_map(|r| {
                        rows.iter().find(|c| c.shape == *conv && c.mode == mode && (c.fill - r.fill).abs() < 1e-9).map(|c| 100.0 * (r.liquid.threshold_g - c.liquid.threshold_g) / c.liquid.threshold_g)
                    }).collect();
                    if g.is_empty() {
                        continue;
                    }
                    let mean = g.iter().sum::<f64>() / g.len() as f64;
                    let (mn, mx) = g.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
                    writeln!(gcsv, "{opt},{conv},{},{lo},{hi},{mean:.3},{mn:.3},{mx:.3},{}", mode_name(mode), g.len())?;
                    writeln!(md, "| {opt} | {conv} | {} | {lo:.1}-{hi:.1} | {mean:+.2} | {mn:+.2} | {mx:+.2} |", mode_name(mode)).ok();
                }
            }
        }
    }
    gcsv.flush()?;
    // crossover of circular vs modified-oval under constant cargo load
    let mut summary = String::new();
    if sections.iter().any(|(n, _)| n == "circular") && sections.iter().any(|(n, _)| n == "modified_oval") {
        for mode in [LoadMode::ConstantLoad, LoadMode::VariableLoad] {
            let c = curve("circular", mode, &|r| r.liquid.threshold_g);
            let o = curve("modified_oval", mode, &|r| r.liquid.threshold_g);
            let d: Vec<(f64, f64)> = c.iter().zip(&o).map(|(c, o)| (c.0, c.1 - o.1)).collect();
            let cross: Vec<String> = d.windows(2).filter(|w| (w[0].1 > 0.0) != (w[1].1 > 0.0)).map(|w| {
                let f = w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1);
                format!("{f:.3} ({} above)", if w[0].1 > 0.0 { "modified_oval" } else { "circular" })
            }).collect();
            writeln!(summary, "{} cargo load: circular - modified_oval threshold changes sign at fill {}", mode_name(mode), if cross.is_empty() { "none in the range".to_string() } else { cross.join(", ") }).ok();
        }
    }
    let md_path = a.out.join("gains.md");
    std::fs::write(&md_path, format!("# Relative gains in rollover threshold of the optimal tanks over the conventional ones\n\nIn place of the thesis' Tables 3.4-3.5 (lost from our copy). Gain = (optimal - conventional) / conventional, liquid cargo, steady turn.\n\n{md}\n{summary}"))?;
    println!("wrote {} and {}", gains_path.display(), md_path.display());
    print!("{md}{summary}");
    Ok(())
}
