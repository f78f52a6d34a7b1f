//! How the default configuration was chosen, and what it gives on the shared recordings.
//!
//! # The defaults
//!
//! | parameter | default | why |
//! | --- | --- | --- |
//! | `detector.kind` | SHOE | the only statistic that meets every figure below (also Skog et al.'s finding) |
//! | `detector.window_s` | 0.025 s | flat from 0 to 0.06 s; 5–11 samples at 200–400 Hz |
//! | `detector.threshold` γ | 7e4 | the best OpenShoe closure of the sweep; every loop closes from 5e4 to 4e5, but above 1e5 the long walk and the spiral climb suffer (table 1) |
//! | `detector.sigma_a_m_s2`, `sigma_g_rad_s` | 0.01 m/s², 0.1 °/s | OpenShoe's; only γσ² matters |
//! | `detector.gate_speed_m_s` | 1 m/s | no resting foot's INS speed is that high; a mid-swing lull's is (section 6) |
//! | `detector.min_run_s` | 0.1 s | a lull lasts tens of ms, a stance 150 ms or more |
//! | `alignment.max_standing_s` | 30 s | the paper's T_bias |
//! | `alignment.min_standing_s` | 1 s | shorter cannot give a bias |
//! | `alignment.max_rate_deviation_rad_s` | 1 °/s | above standing sway, below a foot turning before the first step (table 3) |
//! | `alignment.stillness_time_constant_s` | 0.5 s | sway averages out, a turn does not |
//! | `alignment.bias_time_constant_s` | 2 s | the bias at the end of the standing, not its average (table 2) |
//! | `filter.velocity_random_walk_m_s_rt_s` | 0.03 m/s/√s | OpenShoe's 0.5 m/s² per sample at 250 Hz as a density |
//! | `filter.angle_random_walk_rad_rt_s` | 1e-4 rad/√s | yaw only; table 4: larger values let the updates turn the heading |
//! | `filter.tilt_random_walk_rad_rt_s` | 1e-4 rad/√s | the recordings' sensors are calibrated; larger values cost the OpenShoe loop (0.34 m at 1e-3, limit 0.3 m) and the stairs' climb (2.57 m at 1e-3, about 3 m walked) (table 4b); a gyro whose horizontal bias drifts after the alignment, e.g. the simulated nIMU, needs 1e-3 (docs/reproduction.md, "Positions") |
//! | `filter.zupt_velocity_std_m_s` | 0.01 m/s | OpenShoe's; flat from 0.003 to 0.03 |
//! | `footfall.min_stance_s` | 0.05 s | a running stance is 0.15 s or more |
//! | `footfall.merge_gap_s` | 0.2 s | no real swing is that short; splits of one stance are (table 5) |
//! | `gravity` | 9.806 65 m/s² | the value hardly matters: 9.54–9.93 m/s² move the loop closures by at most 2 cm and the climbs by at most 0.2 m |
//!
//! # The recordings and the figures
//!
//! `cargo run --release -p pdr-zupt --example survey -- PARAM V1 V2 …` runs the six shared
//! recordings (`../shared/data`, see their READMEs) with one parameter changed and prints,
//! for each, the figure the acceptance tests check (`tests/recordings.rs`) and the number of
//! footfalls:
//!
//! - `short`, `long` (x-io NGIMU, ~400 Hz, tilted sensor): horizontal closure \[m] (limits
//!   0.05 and 0.25 m), footfalls (about 16 and 38), end height.
//! - `openshoe` (GX2, 250 Hz): horizontal closure (limit 0.3 m), footfalls (48).
//! - `straight` (x-IMU, 256 Hz): end's lateral offset from the line of the first four
//!   footfalls, in % of the distance along it (limit 2 %), footfalls (13).
//! - `stairs`, `spiral` (x-IMU): end height \[m] (README: about 3 m and 5.8 m).
//!
//! With the defaults:
//!
//! ```text
//! short    0.008 m / 16 footfalls, 22.7 m path, end height +0.69 m
//! long     0.083 m / 37 footfalls, 56.9 m path, end height −0.12 m
//! openshoe 0.144 m / 47 footfalls, 77.2 m path, end height −0.23 m
//! straight −1.65 % of 18.6 m / 13 footfalls
//! stairs   +3.26 m / 35 footfalls
//! spiral   +5.90 m / 33 footfalls
//! ```
//!
//! For comparison, other implementations on the same files (figures given with the task):
//! short 0.023 (OpenShoe) / 0.049 (pyshoe SHOE) / 0.059 (x-io); long 0.131 / 0.356 / 0.362;
//! OpenShoe trial 0.697 / 0.586 / 0.244.
//!
//! ## 1. SHOE threshold γ
//!
//! ```text
//! γ      short          long           openshoe       straight  stairs  spiral
//! 2e4    0.017 m / 13   7.079 m / 10   0.606 m / 44   −1.82 %   +3.10   +6.11
//! 3e4    0.009 m / 16   0.196 m / 27   0.363 m / 46   −1.81 %   +3.15   +6.09
//! 5e4    0.020 m / 16   0.084 m / 37   0.183 m / 47   −1.67 %   +3.21   +6.06
//! 7e4    0.008 m / 16   0.083 m / 37   0.144 m / 47   −1.65 %   +3.26   +5.90   ← default
//! 1e5    0.008 m / 16   0.128 m / 37   0.176 m / 47   −1.63 %   +3.31   +5.82
//! 1.4e5  0.006 m / 16   0.129 m / 37   0.188 m / 47   −1.63 %   +3.36   +5.78
//! 2e5    0.010 m / 16   0.146 m / 37   0.199 m / 47   −1.63 %   +3.50   +5.62
//! 4e5    0.023 m / 16   0.199 m / 37   0.248 m / 47   −1.65 %   +3.70   +3.85
//! ```
//!
//! Below 5e4 the NGIMU walker's stances (the foot rocks: the statistic rarely drops below
//! 1e4 there) are missed or cut short and the long walk loses footfalls; at 2e4 so many are
//! missed that the INS speed passes the speed gate between them and the long walk is lost
//! (section 6). Above 1e5 the updates reach into heel-off and heel-strike, and the OpenShoe
//! loop and the spiral's climb suffer. γ = 7e4 means "stance" while the specific force is within about 2.6 m/s² of g or
//! the rate below about 26 °/s (each term alone).
//!
//! ## 2. Gyro-bias averaging
//!
//! The heading drift dominates every closure, and it is set by the gyro bias the alignment
//! leaves. A plain mean over the whole standing is worse than a mean that forgets with a
//! time constant of a few seconds: the NGIMU's bias still settles during its 12–14 s of
//! standing (the first 1.5 s of the short walk read 0.5–0.7 °/s, later 0.2–0.3 °/s), so the
//! latest seconds predict the walking bias best.
//!
//! ```text
//! τ_bias  short    long     openshoe  straight
//! 1 s     0.051    0.435    0.262     −1.54 %
//! 1.5 s   0.025    0.187    0.115     −1.58 %
//! 2 s     0.008    0.083    0.144     −1.65 %   ← default
//! 3 s     0.015    0.060    0.272     −1.75 %
//! 5 s     0.043    0.117    0.272     −1.85 %
//! 30 s    0.078    0.168    0.272     −1.91 %   (plain mean; OpenShoe stands only 2.9 s)
//! none    0.024    0.203    0.286     −4.13 %   (no bias removed, as OpenShoe does)
//! ```
//!
//! Below 1.5 s the estimate is noisy; the plain mean fails the short walk; no bias fails the
//! straight line (the x-IMU's heading bias is 0.25 °/s). This is the least certain of the
//! defaults: three sensors and one recording each at 2–14 s of standing.
//!
//! ## 3. End of the standing
//!
//! The walking threshold calls a slowly turning foot "stance"; the short walk's foot turns at
//! 2–15 °/s for 2 s before the first step. Averaging that as bias, and not integrating it,
//! spoils the walk. The standing therefore also ends when the rate, low-passed with 0.5 s,
//! leaves the running mean by `max_rate_deviation_rad_s`. Standing sway reaches 0.2–0.7 °/s
//! on that low-pass (largest on the x-IMU), the short walk's turn passes 1 °/s at 13.9 s.
//!
//! ```text
//! limit     short    long     openshoe  straight
//! 0.5 °/s   0.009    0.429    0.530     −2.07 %   (sway ends the long walk's and OpenShoe's standings)
//! 1 °/s     0.008    0.083    0.144     −1.65 %   ← default
//! 2 °/s     0.151    0.444    0.315     −0.01 %
//! none      1.039    0.651    0.315     +7.58 %
//! ```
//!
//! ## 4. Filter noises
//!
//! ```text
//! ARW [rad/√s]  short   long    openshoe  straight    VRW [m/s/√s]  short   long    openshoe  straight
//! 3e-5          0.008   0.079   0.131     −1.65 %     0.01          0.013   0.102   0.328     −1.98 %
//! 1e-4          0.008   0.083   0.144     −1.65 %     0.03          0.008   0.083   0.144     −1.65 %
//! 3e-4          0.010   0.114   0.331     −1.67 %     0.1           0.003   0.090   0.277     −1.55 %
//! 1e-3          0.025   0.425   1.775     −1.95 %
//! ```
//!
//! The angle random walk is the yaw's process noise only (roll and pitch have their own,
//! below, left at 1e-4 here). A large one lets the zero-velocity updates turn the heading
//! through the weak coupling of yaw to velocity during the swing; on the OpenShoe loop that
//! does more harm than good. 1e-4 rad/√s (0.34 °/√h) is lower than the sensors' true noise:
//! it is a tuning of how far the filter may re-attribute velocity errors to attitude, not a
//! sensor model; 3e-5 does better still on the OpenShoe loop (0.131 m) but leaves the filter
//! almost no say over the heading, so the middle of the plateau is kept. The measurement
//! noise (0.003–0.03 m/s) and the window (0–0.06 s) change the closures by at most 5 cm
//! (the largest: the OpenShoe loop, 0.196 m at 0.003 m/s).
//!
//! The roll and pitch process noise, `tilt_rw` (table 4b; end heights of the three loops
//! \[m] on the right):
//!
//! ```text
//! tilt_rw [rad/√s]  short   long    openshoe  straight  stairs  spiral   heights short/long/openshoe
//! 1e-4              0.008   0.083   0.144     −1.65 %   +3.26   +5.90    +0.69 / −0.12 / −0.23   ← default
//! 3e-4              0.006   0.078   0.252     −1.60 %   +2.99   +5.74    +0.64 / +0.21 / −0.48
//! 5e-4              0.006   0.071   0.291     −1.57 %   +2.81   +5.64    +0.59 / +0.42 / −0.56
//! 1e-3              0.009   0.063   0.343     −1.58 %   +2.57   +5.50    +0.50 / +0.63 / −0.64
//! 3e-3              0.017   0.059   0.377     −1.65 %   +2.31   +5.31    +0.42 / +0.77 / −0.82
//! ```
//!
//! The recordings' sensors are calibrated and their horizontal gyro biases stay where the
//! alignment put them, so a larger tilt noise only lets the stance updates trade velocity
//! errors for tilt: the long NGIMU loop closes a little better (0.083 → 0.059 m), but the
//! OpenShoe loop fails its 0.3 m from 1e-3 on (0.291 m already at 5e-4), the stairs' climb
//! shrinks from 3.26 to 2.57 m at 1e-3 (about 3 m walked) and the spiral's from 5.90 to
//! 5.50 m (about 5.8 m), and every loop's end height moves away from its start. A gyro whose
//! horizontal bias drifts after the alignment needs the opposite: the simulated nIMU
//! (0.1–0.3 °/s of drift) needs 1e-3, with which loop1800 seed 1 measures 0.9994 of its
//! length against 1.1476 at 1e-4 (docs/reproduction.md, "Positions").
//!
//! ## 5. Footfall merging
//!
//! ```text
//! merge_gap  short  long  (footfalls; the closures do not change)
//! 0.05 s     23     53
//! 0.1 s      19     43
//! 0.2 s      16     37    ← default; the READMEs' counts
//! ```
//!
//! The NGIMU walker's foot rocks in mid-stance, long enough (up to 0.1 s) to split a stance
//! in two. The split halves are 0.2 s apart and 2 mm from each other, so only the count
//! changes. On the synthetic walks (`tests/synthetic.rs`) every footfall is found exactly.
//!
//! ## 6. The speed gate
//!
//! On the project's simulated walks (crates/walk-sim, perfect sensor, 100–400 Hz) the foot
//! passes mid-swing at 4–5 m/s with almost no rotation and acceleration for a few samples;
//! SHOE at 7e4 calls that stance, and without the gate the updates there zero the velocity
//! of a fast-moving foot: a 1000 m straight out-and-back walk ended 13–48 m above its start
//! and 16–28 m from it (truth: 1.5 m). With the gate
//! (stance used only at an INS speed ≤ 1 m/s, or after 0.1 s of stance) the same walks give
//! the right path length (1002 m for 1000 m) and every footfall but the walk start, and the
//! real recordings are unchanged except the OpenShoe loop (0.209 m → 0.144 m without and
//! with). `tests/synthetic.rs` has a walk built to contain such lulls. A gate of 0.5 m/s
//! starts to refuse real stances after long swings (the long walk loses a footfall).
//!
//! ```text
//! gate      short    long          openshoe
//! 0.5 m/s   0.008    0.043 / 36    0.195 / 46
//! 1 m/s     0.008    0.083 / 37    0.144 / 47   ← default
//! none      0.008    0.083 / 37    0.209 / 47
//! ```
//!
//! The gate's price: when the INS speed error itself passes 1 m/s (long stretches with no
//! stance, as with γ = 2e4 above), short stances are refused too and only stances of 0.1 s
//! bring it back.
//!
//! ## 7. The other detectors
//!
//! With their own tuned defaults (`DetectorConfig::default_for`):
//!
//! ```text
//! ARE, 0.025 s, γ 1e5   0.023 / 16   0.127 / 37   0.187 / 47   −1.63 %   +3.43   +5.32
//! MV,  0.1 s,   γ 1e3   0.088 / 13   1.842 / 24   0.216 / 37   −1.63 %   +3.12   +17.12
//! MAG, 0.05 s,  γ 3e3   0.042 / 16   0.699 / 37   0.116 / 47   −1.73 %   +3.28   +5.62
//! ```
//!
//! The angular-rate energy also meets every figure here, a little behind SHOE (as in Skog et
//! al.), but it cannot see a foot that slides or is carried without turning. The
//! accelerometer-only statistics cannot tell a moving foot with little acceleration from a
//! resting one (MV misses most of the spiral's stances), and MAG is offset by any
//! accelerometer scale error (the x-IMU reads 0.973 g at rest: 700 in units of σ_a² per
//! sample).
//!
//! # What disagrees with common sense, and why
//!
//! - The short walk ends 0.69 m *above* its start while closing horizontally to 1 cm. Its
//!   height moves between −0.34 and +0.93 m with the alignment settings (tables 2 and 3:
//!   +0.30 m with no bias, +0.47 m with the plain mean), far more than the horizontal closure
//!   does. A tilt error fixed in the sensor frame (an accelerometer bias or misalignment the
//!   9-state filter cannot estimate, which it absorbs as tilt at every stance) projects each
//!   stride's forward motion into height: 1.7° gives the 4.3 cm per stride seen here. The long
//!   walk and the OpenShoe loop end within 0.25 m of their start height (−0.12 and −0.23 m).
//! - The x-IMU reads 0.973 g at rest, a 0.26 m/s² vertical error against 9.81 m/s². Setting
//!   gravity to the measured 9.54 m/s² moves the stairs' climb by 2 cm: the updates and the
//!   position–velocity correlation remove a constant vertical acceleration error stride by
//!   stride (for a constant error the filter's position correction at the end of a swing is
//!   exact). The spiral's climb moves by 0.18 m, through the detector, whose SHOE term also
//!   uses g and so shifts the stance edges.
