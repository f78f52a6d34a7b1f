//! Splits the drift-only heading error of the `nimu` preset into its terms (each term alone):
//!
//! ```text
//! cargo run --release -p walk-sim --example drift_terms [-- SCENARIO SEEDS]
//! ```

use walk_sim::{ImuErrorModel, SimConfig, SimError, simulate};

fn only(term: &str) -> ImuErrorModel {
    let full = match std::env::var("PRESET").as_deref() {
        Ok("tactical") => ImuErrorModel::tactical(),
        _ => ImuErrorModel::nimu(),
    };
    let mut m = ImuErrorModel::perfect();
    m.unit_spread_decades = full.unit_spread_decades;
    match term {
        "g" => m.gyro_g_sensitivity_rad_s_per_m_s2 = full.gyro_g_sensitivity_rad_s_per_m_s2,
        "g2" => m.gyro_g2_sensitivity_rad_s_per_m2_s4 = full.gyro_g2_sensitivity_rad_s_per_m2_s4,
        "temp" => {
            m.gyro_temp_coeff_rad_s_per_k = full.gyro_temp_coeff_rad_s_per_k;
            m.temperature_change_k = full.temperature_change_k;
            m.temperature_tau_s = full.temperature_tau_s;
        }
        "flicker" => m.gyro_bias_instability_rad_s = full.gyro_bias_instability_rad_s,
        "sf" => m.gyro_scale_factor_sd = full.gyro_scale_factor_sd,
        _ => m = full,
    }
    m
}

fn main() -> Result<(), SimError> {
    let mut args = std::env::args().skip(1);
    let scenario = args.next().unwrap_or_else(|| "loop1800".to_string());
    let seeds: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(5);
    let r2d = 180.0 / std::f64::consts::PI;
    // The walking-only excitation of the g²-term: mean |f|² − g² while walking.
    let w = simulate(&SimConfig::named(&scenario, "perfect", 1)?)?;
    let g2 = walk_sim::GRAVITY_M_S2 * walk_sim::GRAVITY_M_S2;
    let walking: Vec<f64> = w
        .samples
        .iter()
        .filter(|s| s.t_s >= w.summary.walk_start_s && s.t_s <= w.summary.walk_end_s)
        .map(|s| s.accel_m_s2.iter().map(|a| a * a).sum::<f64>() - g2)
        .collect();
    println!(
        "{scenario}: mean |f|² − g² while walking = {:.1} (m/s²)²",
        walking.iter().sum::<f64>() / walking.len() as f64
    );
    println!("{scenario}: final drift-only heading error, degrees, per term alone");
    println!("  seed        g       g2     temp  flicker       sf      all");
    for seed in 1..=seeds {
        let mut row = format!("  {seed:4}");
        for term in ["g", "g2", "temp", "flicker", "sf", "all"] {
            let mut c = SimConfig::named(&scenario, "perfect", seed)?;
            c.imu = only(term);
            let w = simulate(&c)?;
            row.push_str(&format!(" {:8.1}", w.summary.final_drift_heading_rad * r2d));
        }
        println!("{row}");
    }
    Ok(())
}
