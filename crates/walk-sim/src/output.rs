//! The files of a simulated walk: `imu.csv`, `truth_footfalls.csv`, `truth_samples.csv`,
//! `truth.json`.
//!
//! Numbers are written with Rust's shortest round-trip formatting (`{}`), which is exact and
//! deterministic: the same walk always gives the same bytes.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::Path as FsPath;

use serde::Serialize;

use crate::error::SimError;
use crate::sim::Walk;

/// Header of `imu.csv` (the generic IMU CSV of the project).
pub const IMU_CSV_HEADER: &str = "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2";
/// Header of `truth_footfalls.csv`.
pub const FOOTFALLS_CSV_HEADER: &str =
    "t_s,x_m,y_m,z_m,heading_deg,foot_yaw_deg,segment,step_m,drift_up_deg_s,drift_heading_deg";
/// Header of `truth_samples.csv`.
pub const SAMPLES_CSV_HEADER: &str =
    "t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,roll_deg,pitch_deg,yaw_deg,drift_up_deg_s,stance";
/// The four file names written by [`Walk::write_dir`].
pub const OUTPUT_FILES: [&str; 4] = [
    "imu.csv",
    "truth_footfalls.csv",
    "truth_samples.csv",
    "truth.json",
];

const R2D: f64 = 180.0 / core::f64::consts::PI;

#[derive(Serialize)]
struct Conventions {
    navigation_frame: &'static str,
    body_frame: &'static str,
    attitude: &'static str,
    heading: &'static str,
    origin: &'static str,
    accelerometer: &'static str,
    gravity_model: &'static str,
    footfall: &'static str,
    drift: &'static str,
}

#[derive(Serialize)]
struct TruthJson<'a> {
    format: &'static str,
    generator: &'static str,
    scenario: &'a str,
    description: &'a str,
    seed: u64,
    rate_hz: f64,
    samples: usize,
    footfalls: usize,
    strides: usize,
    distance_m: f64,
    path_length_m: f64,
    duration_s: f64,
    walk_start_s: f64,
    walk_end_s: f64,
    gravity_m_s2: f64,
    truth_decimation: usize,
    static_drift_up_deg_s: f64,
    final_drift_heading_deg: f64,
    mean_abs_drift_heading_deg: f64,
    conventions: Conventions,
    files: [&'static str; 4],
    unit: &'a crate::imu::UnitErrors,
    config: &'a crate::sim::SimConfig,
}

impl Walk {
    /// Writes `imu.csv`.
    pub fn write_imu_csv<W: Write>(&self, w: W) -> io::Result<()> {
        let mut w = BufWriter::new(w);
        writeln!(w, "{IMU_CSV_HEADER}")?;
        for s in &self.samples {
            let (g, a) = (s.gyro_rad_s, s.accel_m_s2);
            writeln!(
                w,
                "{},{},{},{},{},{},{}",
                s.t_s, g[0], g[1], g[2], a[0], a[1], a[2]
            )?;
        }
        w.flush()
    }

    /// Writes `truth_footfalls.csv`.
    pub fn write_truth_footfalls_csv<W: Write>(&self, w: W) -> io::Result<()> {
        let mut w = BufWriter::new(w);
        writeln!(w, "{FOOTFALLS_CSV_HEADER}")?;
        for f in &self.truth_footfalls {
            let p = f.position_m;
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{}",
                f.t_s,
                p[0],
                p[1],
                p[2],
                f.heading_rad * R2D,
                f.foot_yaw_rad * R2D,
                f.segment,
                f.step_m,
                f.drift_up_rad_s * R2D,
                f.drift_heading_rad * R2D
            )?;
        }
        w.flush()
    }

    /// Writes `truth_samples.csv`.
    pub fn write_truth_samples_csv<W: Write>(&self, w: W) -> io::Result<()> {
        let mut w = BufWriter::new(w);
        writeln!(w, "{SAMPLES_CSV_HEADER}")?;
        for s in &self.truth_samples {
            let (p, v) = (s.position_m, s.velocity_m_s);
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{},{},{}",
                s.t_s,
                p[0],
                p[1],
                p[2],
                v[0],
                v[1],
                v[2],
                s.roll_rad * R2D,
                s.pitch_rad * R2D,
                s.yaw_rad * R2D,
                s.drift_up_rad_s * R2D,
                u8::from(s.stance)
            )?;
        }
        w.flush()
    }

    /// `truth.json`: scenario, seed, every parameter, the realised unit, summary figures and
    /// the conventions.
    pub fn truth_json(&self) -> String {
        let s = &self.summary;
        let doc = TruthJson {
            format: "walk-sim truth 1",
            generator: concat!("walk-sim ", env!("CARGO_PKG_VERSION")),
            scenario: &self.config.scenario.name,
            description: &self.config.scenario.description,
            seed: s.seed,
            rate_hz: s.rate_hz,
            samples: s.samples,
            footfalls: s.footfalls,
            strides: s.footfalls.saturating_sub(1),
            distance_m: s.distance_m,
            path_length_m: s.path_length_m,
            duration_s: s.duration_s,
            walk_start_s: s.walk_start_s,
            walk_end_s: s.walk_end_s,
            gravity_m_s2: s.gravity_m_s2,
            truth_decimation: s.truth_decimation,
            static_drift_up_deg_s: s.static_drift_up_rad_s * R2D,
            final_drift_heading_deg: s.final_drift_heading_rad * R2D,
            mean_abs_drift_heading_deg: s.mean_abs_drift_heading_rad * R2D,
            conventions: Conventions {
                navigation_frame: "ENU: x east, y north, z up",
                body_frame: "FLU: x forward along the foot, y left, z up when the foot is flat",
                attitude: "body-to-ENU R = Rz(yaw) Ry(pitch) Rx(roll); pitch positive = toe down",
                heading: "counter-clockwise from +x, left turn positive, continuous (unwrapped)",
                origin: "the IMU's position at footfall 0",
                accelerometer: "specific force, +g on the up axis at rest",
                gravity_model: "constant 9.80665 m/s^2 along -z; no Earth rotation",
                footfall: "middle of a stance phase of the instrumented foot",
                drift: "drift_up = the heading drift an INS with an ideal alignment keeps: \
                        the ENU-vertical component, in the true attitude, of the gyro's error \
                        (turn-on bias, bias instability, temperature, g- and g^2-sensitivity, \
                        scale factor times rate; not white noise or quantisation) minus its \
                        mean over the standing before footfall 0 in body axes (0 while \
                        standing); drift_heading = its integral from footfall 0",
            },
            files: OUTPUT_FILES,
            unit: &s.unit,
            config: &self.config,
        };
        // Serialising plain data with finite numbers cannot fail; fall back to an empty
        // object rather than panic.
        let mut text = serde_json::to_string_pretty(&doc).unwrap_or_else(|_| "{}".to_string());
        text.push('\n');
        text
    }

    /// `imu.csv` as a string.
    pub fn imu_csv_string(&self) -> String {
        to_string(|v| self.write_imu_csv(v))
    }

    /// `truth_footfalls.csv` as a string.
    pub fn truth_footfalls_csv_string(&self) -> String {
        to_string(|v| self.write_truth_footfalls_csv(v))
    }

    /// `truth_samples.csv` as a string.
    pub fn truth_samples_csv_string(&self) -> String {
        to_string(|v| self.write_truth_samples_csv(v))
    }

    /// Writes the four files into `dir`, creating it if needed. Refuses a directory that
    /// exists and is not empty unless `force` is set; with `force`, only the four files are
    /// replaced. Each file is written under a temporary name and renamed into place, so a
    /// reader never sees a half-written file.
    pub fn write_dir(&self, dir: &FsPath, force: bool) -> Result<(), SimError> {
        let io_err = |path: &FsPath| {
            let path = path.to_path_buf();
            move |source| SimError::Io { path, source }
        };
        if dir.exists() {
            let mut entries = fs::read_dir(dir).map_err(io_err(dir))?;
            if entries.next().is_some() && !force {
                return Err(SimError::OutputNotEmpty {
                    path: dir.to_path_buf(),
                });
            }
        } else {
            fs::create_dir_all(dir).map_err(io_err(dir))?;
        }
        for name in OUTPUT_FILES {
            let tmp = dir.join(format!(".{name}.tmp"));
            let dest = dir.join(name);
            let file = fs::File::create(&tmp).map_err(io_err(&tmp))?;
            let written = match name {
                "imu.csv" => self.write_imu_csv(&file),
                "truth_footfalls.csv" => self.write_truth_footfalls_csv(&file),
                "truth_samples.csv" => self.write_truth_samples_csv(&file),
                _ => (&file).write_all(self.truth_json().as_bytes()),
            };
            written
                .and_then(|()| file.sync_all())
                .map_err(io_err(&tmp))?;
            fs::rename(&tmp, &dest).map_err(io_err(&dest))?;
        }
        Ok(())
    }
}

fn to_string(f: impl FnOnce(&mut Vec<u8>) -> io::Result<()>) -> String {
    let mut v = Vec::new();
    // Writing to a Vec cannot fail, and the writers emit only ASCII.
    let _ = f(&mut v);
    String::from_utf8_lossy(&v).into_owned()
}
