//! Runs the shared recordings through the estimator and prints closure, climb and footfall
//! figures; with arguments, sweeps a parameter. Used to choose the defaults in
//! `pdr_zupt::defaults`:
//!
//! ```text
//! cargo run --release -p pdr-zupt --example survey
//! cargo run --release -p pdr-zupt --example survey -- threshold 1e4 3e4 1e5 3e5
//! cargo run --release -p pdr-zupt --example survey -- mv arw=1e-4 threshold 1e3 1e4
//! ```
#![allow(clippy::unwrap_used, clippy::expect_used)]

#[path = "../tests/common/mod.rs"]
mod common;

use pdr_zupt::PdrConfig;

fn apply(c: &mut PdrConfig, name: &str, v: f64) {
    match name {
        "threshold" => c.detector.threshold = v,
        "window" => c.detector.window_s = v,
        "vrw" => c.filter.velocity_random_walk_m_s_rt_s = v,
        "arw" => c.filter.angle_random_walk_rad_rt_s = v,
        "tilt_rw" => c.filter.tilt_random_walk_rad_rt_s = v,
        "zupt" => c.filter.zupt_velocity_std_m_s = v,
        "min_stance" => c.footfall.min_stance_s = v,
        "merge" => c.footfall.merge_gap_s = v,
        "sigma_g" => c.detector.sigma_g_rad_s = v,
        "skip" => {}
        "max_standing" => c.alignment.max_standing_s = v,
        "g" => c.gravity = pdr_zupt::GravityModel::Constant { g_m_s2: v },
        "min_run" => c.detector.min_run_s = v,
        "gate" => c.detector.gate_speed_m_s = v,
        "tilt0" => c.filter.initial_tilt_std_rad = v.to_radians(),
        "bias_tau" => c.alignment.bias_time_constant_s = v,
        "max_dev" => c.alignment.max_rate_deviation_rad_s = v.to_radians(),
        "bias" => c.alignment.estimate_gyro_bias = v > 0.5,
        "bias_threshold" => {
            c.alignment.estimate_gyro_bias = false;
            c.detector.threshold = v;
        }
        other => panic!("unknown parameter {other}"),
    }
}

fn kind(c: &mut PdrConfig, k: &str) {
    use pdr_zupt::{DetectorConfig, DetectorKind};
    let kind = match k {
        "shoe" => DetectorKind::Shoe,
        "mv" => DetectorKind::AccelVariance,
        "mag" => DetectorKind::AccelMagnitude,
        "are" => DetectorKind::AngularRateEnergy,
        _ => return,
    };
    c.detector = DetectorConfig::default_for(kind);
}

fn main() {
    let Some(recs) = common::recordings() else {
        return;
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut base = PdrConfig::default();
    let mut rest = &args[..];
    if let Some(k) = rest.first()
        && ["shoe", "mv", "mag", "are"].contains(&k.as_str())
    {
        kind(&mut base, k);
        rest = &rest[1..];
    }
    // Leading `name=value` arguments change the base configuration.
    while let Some((k, v)) = rest.first().and_then(|a| a.split_once('=')) {
        apply(&mut base, k, v.parse().unwrap());
        rest = &rest[1..];
    }
    let (name, values): (String, Vec<f64>) = match rest.split_first() {
        Some((n, vs)) => (n.clone(), vs.iter().map(|v| v.parse().unwrap()).collect()),
        None => ("default".into(), vec![f64::NAN]),
    };
    println!(
        "{:>10} {:>10} | short closure/ff | long closure/ff | openshoe closure/ff | straight lat%/ff | stairs climb/ff | spiral climb/ff",
        "param", "value"
    );
    for v in values {
        let mut c = base;
        if !v.is_nan() {
            apply(&mut c, &name, v);
        }
        let mut line = format!("{name:>10} {v:>10.4e} |");
        let skip = if name == "skip" { v } else { 0.0 };
        for r in &recs {
            let samples: Vec<_> = r
                .samples
                .iter()
                .filter(|s| s.t_s >= skip)
                .copied()
                .collect();
            let run = common::run(c, &samples);
            let n = run.footfalls.len();
            let cell = match r.name {
                "straight" => {
                    let (lat, along) = common::lateral_fraction(&run, 4);
                    format!(" {:+.2}% {:.1}m/{n}", 100.0 * lat / along, along)
                }
                "stairs" | "spiral" => format!(" {:+.2}m/{n}", run.end()[2]),
                _ => format!(
                    " {:.3}m/{n} ({:.0}m, z {:+.2})",
                    run.closure_m(),
                    run.path_m(),
                    run.end()[2]
                ),
            };
            line.push_str(&cell);
            line.push_str(" |");
        }
        println!("{line}");
    }
}
