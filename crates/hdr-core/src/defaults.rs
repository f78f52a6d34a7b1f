//! How the default increment i_c and threshold θw were chosen.
//!
//! The paper gives τ = 8 s and T_bias = 30 s but neither i_c nor θw (nor the formula of its
//! Eq. 7, see [`crate::attenuator`]). The defaults — **cauchy attenuator, i_c = 0.006 °/s per
//! footfall, θw = 0.2 °/s** — come from the experiment in
//! `crates/hdr-core/examples/defaults_experiment.rs`:
//!
//! ```text
//! cargo run --release -p hdr-core --example defaults_experiment > grid.csv
//! ```
//!
//! # The experiment
//!
//! A walker is simulated per footfall, which is what HDR sees behind a ZUPT INS: footfalls
//! every 1.08 s ± 5 %, 1.4 m strides, on three paths — `straight1000` (the paper's Section
//! 5.1: 500 m, a 180° turn, 500 m back), `loop1800` (Section 5.2: a block with three 90°
//! corners and a street that curves 90° over 150 m, radius 95 m), `corridors` (90° turns every
//! 10–40 m, 400 m). On top of the path: a white foot-placement yaw error of 1.5° per footfall,
//! a slow wander of the walker (Ornstein–Uhlenbeck, 3°, 20 s) and a gyro drift ε: constant at
//! ±0.02, ±0.05, ±0.1, ±0.2 °/s (the range the paper's nIMU shows, whose uncorrected final
//! errors of 40–300° over 12–20 min mean 0.05–0.25 °/s), or a random walk from +0.1 or
//! −0.05 °/s that wanders by about 0.1 °/s in 10 min (temperature). Six seeds each, 180 walks.
//! Every (attenuator, i_c, θw) on a grid is scored by the geometric mean of the improvement in
//! average heading error (NOTES.md's measure) on the two outdoor paths, the paper's setting.
//!
//! Improvement factor (geometric mean over `straight1000` and `loop1800`), cauchy attenuator:
//!
//! ```text
//! i_c \ θw  0.05  0.1  0.2  0.3  0.5  0.8  1.2   (°/s)
//! 0.001     1.3   1.7  2.3  2.6  2.8  2.8  2.7
//! 0.002     1.5   2.4  3.6  3.9  3.9  3.6  3.4
//! 0.004     2.1   3.8  4.7  4.9  4.4  3.8  3.4
//! 0.006     2.7   4.2  5.0  4.9  4.2  3.6  3.2
//! 0.008     3.0   4.4  5.1  5.0  3.9  3.4  3.0
//! 0.012     3.6   4.3  4.9  4.2  3.3  2.9  2.7
//! 0.02      3.4   4.7  3.7  3.3  2.9  2.8  2.6
//! ```
//!
//! The plateau is i_c = 0.004–0.008 °/s with θw = 0.2–0.3 °/s. We take its middle; of two
//! settings that score alike, the smaller i_c has the smaller limit cycle (−I oscillates
//! about the drift by about i_c) and is less disturbed by per-footfall noise.
//!
//! Per path and drift with the defaults (average heading error in degrees, mean of six seeds;
//! selected rows, the rest are printed by the example):
//!
//! ```text
//! drift            straight1000      loop1800        corridors
//!                  uncorr.  HDR      uncorr.  HDR    uncorr.  HDR
//! +0.02 °/s          7.9    4.5       14.1   13.4      4.2    6.1
//! +0.05 °/s         19.6    4.6       35.1   13.4     10.3    6.2
//! +0.10 °/s         39.2    4.9       70.2   13.2     20.5   10.2
//! −0.10 °/s         39.1    5.2       70.2   15.7     20.5   23.5
//! +0.20 °/s         78.3    8.6      140.3   13.0     40.9   29.8
//! −0.20 °/s         78.3    7.4      140.3   17.5     40.9   41.1
//! wandering +0.10   44.6   10.1       82.1   11.7     18.5    9.2
//! ```
//!
//! What this shows, and what it does not:
//! - Outdoors HDR removes most of the drift: 4–11× on the straight walk at drifts of 0.05 °/s
//!   and more, 4.5–11× on the loop at 0.1 °/s and more. Below about 0.02 °/s there is little drift to remove and the
//!   errors HDR makes itself (the paper's Conclusions: curving it cannot tell from drift, and
//!   the residual offset of −I) are of the same size.
//! - Continuous curving is the limit. The same grid with the loop's curve stretched to 300 m
//!   (0.39 °/s, as slow as the drift) gives only 1.4× on the loop, with a corner instead of
//!   the curve 6.8× (`CURVE_M=300` / `CURVE_M=0` in the experiment's environment).
//! - Indoors (`corridors`) HDR does not help, and with the turns all in one sense it can hurt:
//!   the tail of each turn, still in the low-passed rate, pushes I the wrong way. This is the
//!   paper's own finding (about 2× indoors at best, with a weaker low-pass); Heuristic Drift
//!   Elimination is the answer there.
//! - Other attenuators. `cutoff` scores highest here (6.6× at i_c = 0.008, θw = 0.3) but is
//!   the most sensitive to θw (4.4× at θw = 0.5, 2.7× at 0.1, against cauchy's 3.9× and
//!   4.4×); `inverse` peaks at 4.4×; `none` (the basic HDR) at 2.6×. The repetition attenuator
//!   never beats plain cauchy here: its run-length penalty also slows the catch-up after
//!   every turn (best 4.8× with c1 = 0.5, c2 = 1, i_c = 0.02, θw = 0.5; with c1 = 0.2, c2 = 2
//!   at most 2.5×), so it is offered without default parameters.
//! - The experiment is a model. The full pipeline re-checks these defaults end to end, on
//!   real recordings and on simulated walks (below).
//!
//! # The defaults in the full pipeline
//!
//! Real recordings (`../shared/data`; `tests/recordings.rs` in the workspace root): they
//! last 40–70 s, too short for −I to converge on a drift, so what they show is that HDR does
//! not harm a good track. Start-to-end closure in metres, or the straight line's lateral
//! deviation at the end in % of the distance walked:
//!
//! ```text
//! recording                          without HDR   with HDR
//! x-io NGIMU short_walk (22.7 m)        0.008        0.016
//! x-io NGIMU long_walk (56.9 m)         0.083        0.040
//! OpenShoe trial 2 (77.2 m)             0.144        0.134
//! x-IMU straightLine (18.6 m)          −1.65 %      −1.21 %
//! ```
//!
//! Simulated walks through the whole pipeline (walk-sim, the paper's nIMU error model, seeds
//! 1–5; `tests/simulated.rs`), mean over the five walks of the average and the final heading
//! error, uncorrected → HDR:
//!
//! ```text
//! pipeline defaults:
//! straight1000 (1000 m, 13 min)   average 64.6° → 6.5° (10×)     final 137.2° → 6.0° (23×)
//! loop1800     (1820 m, 23 min)   average 149.5° → 20.3° (7.4×)  final 328.5° → 34.2° (9.6×)
//! ZUPT filter tilt noise 1e-3 (set for the nIMU):
//! straight1000                    average 58.5° → 5.9° (9.9×)    final 118.3° → 6.2° (19×)
//! loop1800                        average 107.8° → 26.4° (4.1×)  final 219.2° → 54.3° (4.0×)
//! ```
//!
//! (The paper: 6.7× and 15× on its straight walks, 7.1× and 9.4× on its loops; see
//! docs/reproduction.md.) With the default tilt noise the filter's yaw updates over-turn the
//! nIMU walks the way they turn, which inflates the uncorrected loops and flatters HDR on
//! them; with the tilt noise set for the nIMU the loops' step lengths are right and what
//! remains is HDR's own error: on the true heading, without any drift, HDR already averages
//! 24.6° on `loop1800`, because at the curved street's 0.5 °/s (150 m radius) the cauchy
//! attenuator with θw = 0.2 °/s still lets the controller take part of the curve (the
//! cutoff attenuator leaves 7.5° there, 14.3×). The experiment above chose θw on a loop
//! curving at 95 m (0.78 °/s); a walk with slower curves would choose differently, and
//! `loop1800_gentle`, whose curve is as slow as the drift, shows how much worse it gets when
//! a curve looks like drift.
