//! Heuristic Drift Elimination (HDE; Borenstein and Ojeda, J. Navigation 2010), stepped once
//! per footfall.
//!
//! Indoors, people walk along corridors, and a building's corridors run along a few dominant
//! directions: multiples of 90° from some reference. HDE uses that. At every footfall it
//! decides whether the walker is going straight, finds the dominant direction nearest to the
//! heading, and when the two are close it moves a heading correction I one small step towards
//! that direction. While turning, or when no dominant direction is near (a corridor at 45°,
//! crossing a hall), it leaves I alone, so the drift can only accumulate there and is removed
//! again on the next straight along a dominant direction. Unlike HDR, which estimates the
//! drift *rate*, HDE bounds the heading *error* itself.
//!
//! # The loop, per footfall i
//!
//! Input: ψin,i, the heading at the footfall (the INS yaw, or HDR's corrected heading when
//! the two are chained; [`HdeInput`] says which), continuous. Output: ψ_i = ψin,i + I_i.
//!
//! | step | rule |
//! | --- | --- |
//! | straight walking | S_i: the last W input headings ψin,i−W+1 … ψin,i span at most θs (max − min ≤ θs), and, once that has held for M footfalls, the least-squares slope of the last M input headings is at most ρ per footfall (the *slope test*) |
//! | reference | ψref: given (`offset_rad`), or learned from the first L straight footfalls (below) |
//! | nearest dominant direction | D_i = ψref + Δ · round((ψin,i + I_{i−1} − ψref) / Δ), Δ the spacing |
//! | heading error | E_i = ψin,i + I_{i−1} − D_i, in \[−Δ/2, Δ/2] |
//! | binary I-controller | I_i = I_{i−1} − SIGN(E_i) · min(i_c, abs(E_i)) if S_i and abs(E_i) < θc, else I_i = I_{i−1} |
//! | ramps | when the slope test fires, a *ramp* opens and I is handled as below until the walk has been straight for M footfalls in a row, or is straight again after a corner |
//! | heading | ψ_i = ψin,i + I_i |
//!
//! - The controller is the paper's binary I-controller with one change: the last step is
//!   never longer than the error, so a heading that is exactly on a dominant direction stays
//!   there instead of cycling ±i_c around it. With per-footfall heading noise of a degree or
//!   more (foot placement) the steps are almost always full, and I then tracks the *median*
//!   of the error, which makes the correction robust to the odd wild footfall.
//! - I is an angle (rad), not a rate: the loop is first order and cannot oscillate, its
//!   output moves by at most i_c per footfall (outside the opening and closing of a ramp),
//!   and whatever error the drift built up during a turn or a non-dominant stretch is
//!   removed within abs(E)/i_c footfalls of the next dominant straight. Keeping up with a
//!   drift of ε rad/s while walking straight needs i_c > ε·T (T the stride time).
//! - The straightness test reads the *input* headings, never the corrected ones, so the
//!   controller cannot make a turn look straight to itself. Its first part (spread over W)
//!   catches turns at once. The second (slope over M) catches slow curves, which the first
//!   cannot see through the footfall-to-footfall noise: a street curving at 150 m radius
//!   turns 0.5° per stride. Without it, a curve that passes through a dominant direction is
//!   *pinned* there, because the controller can follow any turn slower than i_c per
//!   footfall, and the walker leaves the curve with its whole angle as error.
//! - Learning the reference: while ψref is unknown nothing is corrected; every straight
//!   footfall adds the unit vector at angle (2π/Δ)·ψin,i to a sum (headings that differ by
//!   a multiple of Δ map to the same vector). After L of them, ψref = atan2(sum)·Δ/(2π). If
//!   the vectors disagree (mean resultant length below [`LEARN_MIN_RESULTANT`], that is the
//!   headings scatter by more than about Δ/14 around a grid), the sum is discarded and
//!   learning starts again: a reference from a path that is not on one grid would drag
//!   every later corridor.
//!
//! # Ramps: drift or curve
//!
//! When the slope test fires, the input heading turns steadily while the walker seems to go
//! straight. That *ramp* has two explanations, and the heading alone cannot tell them apart
//! while it lasts:
//!
//! - **drift**: the walker is still on the corridor and the input drifts. The right
//!   correction is the one the controller reached (call it I_drift) and goes on reaching
//!   wherever the slope test lets it;
//! - **curve**: the path curves. Everything the controller did since the ramp began pinned
//!   the curve; the right correction is the one from before the oldest of the M headings the
//!   slope was fitted to (I_curve), held still while the ramp lasts.
//!
//! HDE keeps both, acts on one, and decides when the ramp closes, after M straight footfalls
//! in a row or at the first straight footfall after a corner (a corner ends any curve; it
//! is told from a wild footfall by the heading after the footfalls that failed the spread
//! test being more than θs from the one before them). The explanation acted on stays unless
//! it has lost the dominant directions (abs(E) ≥ θc) and the other one holds them
//! (abs(E) < θc); then HDE switches to the other.
//!
//! Which one it acts on meanwhile depends on the input ([`HdeInput`]): the INS yaw drifts as
//! fast as a street curves (the `nimu` units' walking drift reaches 0.4°/s), so alone HDE
//! acts on the drift explanation, which is what the filter did before ramps were handled;
//! behind HDR the drift is removed already, a ramp is most likely a curve, and HDE acts on
//! the curve explanation, keeping the drift one in reserve for HDR lagging behind a change
//! of the drift (which it does, see below). Behind HDR the drift explanation is held within
//! Δ/2 − θc of the curve explanation, so that switching to it can never move the heading to
//! another dominant direction than the one it is nearest to already: if abs(h_drift − D) <
//! θc then abs(h_curve − D) < Δ/2.
//!
//! Why: with the default parameters and the INS as it is after the alignment fix (the
//! stillness test no longer ends the initial standing on a noise spike, so the gyro bias is
//! removed and the simulated walks drift as designed), `hdr+hde` was worse than HDR alone on
//! `loop1800` (seeds 1–5: 20.70° against 20.33°, 20.85° against 20.60° before walk-sim put
//! its sample times on a whole-nanosecond grid; seeds 1–30: 21.92° against 21.45°, worse on
//! 16 of the 30 walks). The filter then knew no ramps: it did what the drift explanation
//! does, behind HDR too. `examples/hde_experiment.rs -- series` shows three causes:
//!
//! 1. *Pinning in the curve.* HDR takes part of the 150 m curve for drift, so the curve
//!    reaches HDE turning at about ρ (0.2–0.45° per footfall instead of 0.5°). The slope
//!    test fires, passes, fires again; while it passes the controller pins, and only the
//!    slope test stopped it. Over the curve I moved by −3° to −52° (mean −13.6°, seeds
//!    1–30), always against the curve, adding to HDR's own loss; on seed 8 the 52° carried
//!    the heading into the capture of the wrong direction, 90° off for the last 40 % of the
//!    walk. Acting on the curve explanation removes this: −3.1° on average, and what is left
//!    is pinned before the slope shows (M/2 footfalls of the curve) or on two walks where
//!    HDR turns the curve into a ramp slower than ρ.
//! 2. *HDR lagging behind a change of the drift.* After the loop's first corner the INS
//!    heading on several walks drifts 25–30° in 70 footfalls on top of what the gyro's
//!    vertical drift explains (the ZUPT filter's yaw updates: with the default tilt noise
//!    the filter trusts a tilt degrees off on the nIMU walks and, for minutes after each
//!    corner, turns the heading the way the walk turns, see docs/reproduction.md, "The
//!    default tilt noise"; walk-sim's `drift_heading_rad` is the gyro's and does not
//!    contain them), and HDR follows it only slowly. That is a ramp
//!    too, and on walks 11 and 12 following it was what kept HDE on the corridor; simply
//!    rolling back at every ramp made those walks as bad as HDR alone (26° and 24° against
//!    7° and 3°). Keeping the drift explanation in reserve brings them back (11° and 5°).
//! 3. *HDR's loss on the curve.* HDR itself loses −110° to +30° over the curve (it takes
//!    the slow part of the curve for drift and then unlearns it). After the curve the error
//!    is mostly beyond θc, HDE cannot help, and whether the correction it kept from before
//!    the curve helps depends on signs: on this loop HDR's error before the curve is mostly
//!    positive (23 of 30 walks, HDR lagging after the first left corner) and its loss on the
//!    left curve mostly negative (25 of 30), so the kept correction mostly adds to the error.
//!    This one is not HDE's to fix: forgetting I after a curve would win on this loop and
//!    lose on its mirror image; keeping it is right when the signs are independent. It is
//!    why `hdr+hde` still loses to HDR on 11 of the 30 walks.
//!
//! The state is separate from the configuration, `Copy`, and resettable; the filter never
//! allocates and cannot panic on any input.
//!
//! # Default parameters
//!
//! **Δ = 90°, reference learned from L = 8 straight footfalls, i_c = 1° per footfall, W = 2,
//! θs = 10°, M = 32, ρ = 0.3° per footfall, θc = 15°; ramps taken for drift alone and for
//! curves behind HDR**, from the experiment in the facade's `examples/hde_experiment.rs`
//! (`cargo run --release -p hdr --example hde_experiment -- sweep 10`): simulated walks
//! (crates/walk-sim, `nimu` preset, seeds 1–10) through the full pipeline (INS with ZUPT,
//! then HDR and/or HDE); each choice varied on its own around the defaults; the figure is
//! the mean over the ten walks of the average heading error (NOTES.md's measure, footfalls
//! 1..N, against the simulator's true direction of travel) in degrees. `corridors` is 403 m
//! indoors with 90° turns every 10–40 m; `loop1800` the paper's outdoor loop with a street
//! curving 90° at 150 m radius; `loop1800_gentle` the same with a 60° curve at 400 m radius;
//! `straight1000` 500 m out and back.
//!
//! ```text
//!                             corridors      straight1000   loop1800  loop1800_gentle  straight1000
//!                             hde   hdr+hde  hde            hdr+hde   hdr+hde          hdr+hde
//! no correction               17.45 17.45    47.54          78.26     79.33            47.54
//! HDR alone                   13.08 13.08     5.24          18.47     23.45             5.24
//! defaults                     1.93  1.86     4.72          17.86     24.60             1.97
//! ramps as drift in both       1.93  1.86     4.72          22.40     24.29             1.92
//! ramps as curves in both      1.93  1.86    24.20          17.86     24.60             1.97
//! offset_deg = 0 (given)       1.56  1.56     4.37          17.90     24.73             1.74
//! i_c = 0.2°                   4.82  3.01    21.67          17.58     22.71             1.77
//! i_c = 0.5°                   2.11  1.90     5.47          17.59     24.72             1.86
//! i_c = 2°                     1.96  1.92     4.53          19.03     24.85             1.97
//! W = 2, θs = 5°               2.13  2.02     2.70          19.40     22.24             2.10
//! W = 3, θs = 10°              2.27  2.23     4.98          17.88     22.28             2.30
//! W = 4, θs = 10°              2.40  2.40     5.03          17.86     21.99             2.48
//! no slope test (M = 0)        1.93  1.86     1.95          45.60     24.35             1.92
//! M = 16, ρ = 0.3°             2.01  2.66     2.78          18.04     25.13             2.72
//! M = 24, ρ = 0.3°             1.94  1.95     4.05          18.05     24.76             2.05
//! M = 32, ρ = 0.2°             1.93  1.86    10.03          17.59     22.74             2.11
//! M = 32, ρ = 0.4°             1.93  1.86     2.13          18.04     24.33             1.92
//! M = 32, ρ = 0.5°             1.93  1.86     1.96          21.71     24.39             1.92
//! θc = 5°                      2.62  2.02     7.32          17.91     23.56             2.00
//! θc = 10°                     1.94  1.87     4.71          18.16     23.62             1.98
//! θc = 25°                     1.93  1.86     4.27          18.45     22.11             1.97
//! L = 2                        3.66  3.37     6.35          19.16     25.84             3.40
//! L = 4                        2.29  2.05     5.06          18.28     25.17             2.20
//! L = 16                       2.06  1.95     4.93          17.98     24.57             2.07
//! ```
//!
//! `loop1800`, `hdr+hde` against HDR alone over 30 walks (`summary 30`; the filter before
//! ramps, that of commit 67e36c8, stepped on the same HDR headings):
//!
//! ```text
//!                               seeds 1–5   1–10    11–20   21–30   1–30    walks no worse than HDR
//! HDR alone                     20.33       18.47   23.43   22.45   21.45
//! before ramps (67e36c8)        20.70       22.40   18.77   24.59   21.92   14 of 30
//! ramps as drift behind HDR     20.70       22.40   19.61   24.59   22.20   13 of 30
//! defaults                      16.42       17.85   18.25   19.63   18.58   19 of 30
//! ```
//!
//! What this shows:
//! - Indoors HDE removes the drift: 17.5° → 1.93° (9.0×) alone and 1.86° behind HDR, where
//!   HDR alone manages 1.3× (the corridors' turns are too frequent for its low-pass). On
//!   seeds 1–5 (the acceptance walks of issue #9): 23.75° → 2.06° (11.5×), HDR 18.44° (1.3×).
//!   Ramps never open there: no leg is M = 32 footfalls long. On all 30 walks and on
//!   `straight1000`, HDE alone gives the same figures as before ramps were handled.
//! - The floor, about 1.6°, is the foot-placement yaw scatter (1.5° per footfall in the
//!   simulator): the INS heading is the foot's, and HDE leaves each footfall's own scatter
//!   in. Learning the reference costs a further 0.4°: the track's frame starts at the foot's
//!   yaw at the walk start, which the scatter puts off the corridor by about a degree; a
//!   given `offset_rad = Some(0.0)` ("I started along a corridor") removes that too.
//! - i_c must exceed the drift per footfall: the `nimu` units drift by up to 0.4°/s while
//!   walking, so 0.2° per footfall cannot hold the heading alone (indoors 2.5× worse),
//!   while 0.5–2° all work indoors; 1° is the middle.
//! - Which explanation of a ramp to act on must follow the input. Taken for curves, HDE
//!   alone loses the corridor on long straights wherever the INS drifts faster than ρ
//!   (`straight1000`: 24.2° against 4.7°); taken for drift behind HDR, it pins the loop's
//!   curve (22.4° against 17.9°, worse than HDR alone). Everything else is the same.
//! - Closing a ramp at a corner matters behind HDR with a shorter M: the slope test then
//!   fires on the longer corridor legs (the walked line wanders, and HDR's heading drifts a
//!   little), and without it the ramp stayed open over the shorter legs after them, none M
//!   footfalls long, with I held still: `corridors` `hdr+hde` 6.6° with M = 16 and 4.6° with
//!   M = 24, against 2.7° and 1.95° now. With M = 32 no leg is long enough.
//! - θs must stay well above the foot scatter: at 5° single wild footfalls restart the
//!   straight run in the curve, the slope test is blind for M footfalls after each, and the
//!   controller pins meanwhile (`loop1800` 19.4°).
//! - ρ is a drift bound: slopes below it are followed, so a curve slower than ρ is pinned
//!   whatever the explanation. HDE alone needs ρ above the INS's walking drift (0.2° costs
//!   `straight1000` 10.0°, 0.4° and 0.5° give 2.1° and 2.0°, and no slope test at all
//!   1.95°), the loop needs it below the rate at which its curve reaches HDE (0.5° lets
//!   HDR's attenuated curve through: 21.7°). 0.3° serves both; users who walk only indoors
//!   can set M = 0, and `hdr-cli tune` finds that from their walks.
//! - Slow curves remain HDE's blind spot: on `loop1800_gentle` (0.19°/s, below ρ) `hdr+hde`
//!   is 1.2° worse than HDR alone, and on the two loop walks (16 and 29) where HDR's heading
//!   turns through the 150 m curve slower than ρ, HDE sees a straight there. HDE assumes a
//!   building.

use core::f64::consts::{PI, TAU};
use core::fmt;

use crate::StepError;

const DEG: f64 = PI / 180.0;

/// The largest straight-walking window W \[footfalls] (the state keeps this many headings).
pub const MAX_WINDOW: usize = 32;

/// Learning restarts if the mean resultant length of the learned vectors is below this: at
/// 0.9 the headings scatter by about 26° in the (2π/Δ)-scaled angle, 6.5° for Δ = 90°.
pub const LEARN_MIN_RESULTANT: f64 = 0.9;

/// A configuration value of [`HdeConfig`] that cannot be used. Each variant names the field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HdeConfigError {
    /// The field is NaN or infinite.
    NonFinite(&'static str),
    /// The field must be strictly positive.
    NotPositive(&'static str),
    /// The field must not be negative.
    Negative(&'static str),
    /// The field is larger than its limit (named in the message).
    TooLarge {
        /// The field.
        field: &'static str,
        /// What it may be at most, in words.
        limit: &'static str,
    },
    /// The field is smaller than its limit (named in the message).
    TooSmall {
        /// The field.
        field: &'static str,
        /// What it must be at least, in words.
        limit: &'static str,
    },
}

impl fmt::Display for HdeConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite(field) => write!(f, "`{field}` must be a finite number"),
            Self::NotPositive(field) => write!(f, "`{field}` must be greater than zero"),
            Self::Negative(field) => write!(f, "`{field}` must not be negative"),
            Self::TooLarge { field, limit } => write!(f, "`{field}` must be at most {limit}"),
            Self::TooSmall { field, limit } => write!(f, "`{field}` must be at least {limit}"),
        }
    }
}

impl core::error::Error for HdeConfigError {}

/// Parameters of [`Hde`], in SI units. Plain data; check it with [`HdeConfig::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HdeConfig {
    /// Δ, the angle between neighbouring dominant directions \[rad]; π/2 for the usual
    /// building, π/4 for one with diagonal corridors. In (0, 2π].
    pub spacing_rad: f64,
    /// ψref, the direction of one corridor in the track's frame \[rad], or `None` to learn
    /// it from the first straight footfalls. The track's frame has heading 0 at the walk
    /// start, so `Some(0.0)` means "I started along a corridor".
    pub offset_rad: Option<f64>,
    /// i_c, the controller's step per footfall \[rad]. ≥ 0; 0 switches the correction off.
    pub ic_rad: f64,
    /// W, the footfalls (the current one included) whose input headings the straightness
    /// test looks at. 2 to [`MAX_WINDOW`].
    pub straight_window: u32,
    /// θs, the largest spread (max − min) of those headings that still counts as straight
    /// \[rad]. ≥ 0.
    pub straight_threshold_rad: f64,
    /// M, the footfalls over which a slow curve is looked for: once the walker has gone
    /// straight (by W and θs) for at least M footfalls, the least-squares slope of the last
    /// M input headings must be at most ρ. 0 switches the curve test off; else 3 to
    /// [`MAX_WINDOW`].
    pub curve_window: u32,
    /// ρ, the largest heading change per footfall, fitted over M footfalls, that still counts
    /// as straight \[rad per footfall]. ≥ 0.
    pub curve_rate_rad: f64,
    /// θc, the capture threshold: only errors of smaller magnitude are corrected \[rad].
    /// In (0, Δ/2].
    pub capture_rad: f64,
    /// L, the straight footfalls the reference is learned from (with `offset_rad = None`).
    /// ≥ 1.
    pub learn_footfalls: u32,
}

impl HdeConfig {
    /// Δ = 90°.
    pub const DEFAULT_SPACING_RAD: f64 = 90.0 * DEG;
    /// i_c = 1° per footfall.
    pub const DEFAULT_IC_RAD: f64 = 1.0 * DEG;
    /// W = 2 footfalls.
    pub const DEFAULT_STRAIGHT_WINDOW: u32 = 2;
    /// θs = 10°.
    pub const DEFAULT_STRAIGHT_THRESHOLD_RAD: f64 = 10.0 * DEG;
    /// M = 32 footfalls.
    pub const DEFAULT_CURVE_WINDOW: u32 = 32;
    /// ρ = 0.3° per footfall.
    pub const DEFAULT_CURVE_RATE_RAD: f64 = 0.3 * DEG;
    /// θc = 15°.
    pub const DEFAULT_CAPTURE_RAD: f64 = 15.0 * DEG;
    /// L = 8 footfalls.
    pub const DEFAULT_LEARN_FOOTFALLS: u32 = 8;

    /// Checks every field; the error names the first one out of range.
    pub fn validate(&self) -> Result<(), HdeConfigError> {
        use HdeConfigError as E;
        finite(self.spacing_rad, "spacing_rad")?;
        if self.spacing_rad <= 0.0 {
            return Err(E::NotPositive("spacing_rad"));
        }
        if self.spacing_rad > TAU {
            return Err(E::TooLarge {
                field: "spacing_rad",
                limit: "a full turn",
            });
        }
        if let Some(offset) = self.offset_rad {
            finite(offset, "offset_rad")?;
        }
        finite(self.ic_rad, "ic_rad")?;
        if self.ic_rad < 0.0 {
            return Err(E::Negative("ic_rad"));
        }
        if self.straight_window < 2 {
            return Err(E::TooSmall {
                field: "straight_window",
                limit: "2 footfalls",
            });
        }
        if self.straight_window as usize > MAX_WINDOW {
            return Err(E::TooLarge {
                field: "straight_window",
                limit: "32 footfalls",
            });
        }
        finite(self.straight_threshold_rad, "straight_threshold_rad")?;
        if self.straight_threshold_rad < 0.0 {
            return Err(E::Negative("straight_threshold_rad"));
        }
        if self.curve_window != 0 && self.curve_window < 3 {
            return Err(E::TooSmall {
                field: "curve_window",
                limit: "3 footfalls (or 0 for no curve test)",
            });
        }
        if self.curve_window as usize > MAX_WINDOW {
            return Err(E::TooLarge {
                field: "curve_window",
                limit: "32 footfalls",
            });
        }
        finite(self.curve_rate_rad, "curve_rate_rad")?;
        if self.curve_rate_rad < 0.0 {
            return Err(E::Negative("curve_rate_rad"));
        }
        finite(self.capture_rad, "capture_rad")?;
        if self.capture_rad <= 0.0 {
            return Err(E::NotPositive("capture_rad"));
        }
        if self.capture_rad > 0.5 * self.spacing_rad {
            return Err(E::TooLarge {
                field: "capture_rad",
                limit: "half the spacing",
            });
        }
        if self.learn_footfalls == 0 {
            return Err(E::TooSmall {
                field: "learn_footfalls",
                limit: "1 footfall",
            });
        }
        Ok(())
    }
}

impl Default for HdeConfig {
    fn default() -> Self {
        Self {
            spacing_rad: Self::DEFAULT_SPACING_RAD,
            offset_rad: None,
            ic_rad: Self::DEFAULT_IC_RAD,
            straight_window: Self::DEFAULT_STRAIGHT_WINDOW,
            straight_threshold_rad: Self::DEFAULT_STRAIGHT_THRESHOLD_RAD,
            curve_window: Self::DEFAULT_CURVE_WINDOW,
            curve_rate_rad: Self::DEFAULT_CURVE_RATE_RAD,
            capture_rad: Self::DEFAULT_CAPTURE_RAD,
            learn_footfalls: Self::DEFAULT_LEARN_FOOTFALLS,
        }
    }
}

fn finite(value: f64, field: &'static str) -> Result<(), HdeConfigError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(HdeConfigError::NonFinite(field))
    }
}

/// What the heading given to [`Hde::step`] is. It decides how HDE explains a *ramp*: a slow,
/// steady turn of that heading while the walker seems to go straight (the slope test of the
/// straightness test firing). A ramp is either gyro drift, which HDE should follow, or a
/// curve in the path, which it must not pin to a dominant direction, and the heading alone
/// cannot tell the two apart while the ramp lasts (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum HdeInput {
    /// The INS yaw (the pipeline's mode `hde`). Its drift is as fast as a street curves (the
    /// `nimu` units' walking drift reaches 0.4°/s, a 150 m curve turns at 0.5°/s), so a ramp
    /// is taken for drift: HDE keeps the correction it made while the ramp built up and goes
    /// on correcting wherever the slope test lets it. The curve explanation is kept in
    /// reserve.
    #[default]
    InsYaw,
    /// A heading whose drift has been removed already: HDR's (mode `hdr+hde`). A ramp in it
    /// is a curve, or HDR lagging behind a change of the drift. HDE takes it for a curve: it
    /// rolls back what it did since the ramp began and holds the correction still. The drift
    /// explanation is kept in reserve.
    DriftCorrected,
}

/// HDE's state between footfalls.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HdeState {
    correction_rad: f64,
    /// Ring buffer of the last input headings; `window_len` of them are valid, the newest at
    /// `window_next − 1`.
    window: [f64; MAX_WINDOW],
    /// The correction I before each footfall in `window` (same slots): what the curve
    /// explanation of a ramp goes back to.
    before: [f64; MAX_WINDOW],
    window_len: u32,
    window_next: u32,
    /// Footfalls in a row, up to the last, that passed the spread test.
    straight_run: u32,
    /// Footfalls in a row, up to the last, that were straight (spread and slope tests).
    clean_run: u32,
    /// A ramp is open: the slope test fired and the walk has not been straight for M
    /// footfalls in a row since, nor straight after a corner.
    ramp: bool,
    /// While a ramp is open: the walker has turned a corner since it opened.
    turned: bool,
    /// While a ramp is open and the spread test is failing: the input heading at the last
    /// footfall before it began to fail, to tell a corner from a wild footfall.
    turn_from_rad: Option<f64>,
    /// While a ramp is open: the correction of the explanation HDE does not act on.
    alternative_rad: f64,
    reference_rad: Option<f64>,
    learn_cos: f64,
    learn_sin: f64,
    learn_count: u32,
    footfalls: u64,
}

impl HdeState {
    /// The state at the start of a walk: no correction, no headings seen, the reference as
    /// given (`None`: still to be learned).
    pub fn starting_with(reference_rad: Option<f64>) -> Self {
        Self {
            correction_rad: 0.0,
            window: [0.0; MAX_WINDOW],
            before: [0.0; MAX_WINDOW],
            window_len: 0,
            window_next: 0,
            straight_run: 0,
            clean_run: 0,
            ramp: false,
            turned: false,
            turn_from_rad: None,
            alternative_rad: 0.0,
            reference_rad,
            learn_cos: 0.0,
            learn_sin: 0.0,
            learn_count: 0,
            footfalls: 0,
        }
    }
    /// I, the correction added to the input heading \[rad].
    pub fn correction_rad(&self) -> f64 {
        self.correction_rad
    }
    /// While a ramp is open, the correction of the other explanation \[rad]: what I would be
    /// had HDE taken the ramp the other way (see [`HdeInput`]).
    pub fn alternative_rad(&self) -> Option<f64> {
        self.ramp.then_some(self.alternative_rad)
    }
    /// ψref, the direction of one corridor \[rad], once given or learned.
    pub fn reference_rad(&self) -> Option<f64> {
        self.reference_rad
    }
    /// Straight footfalls collected so far towards learning the reference.
    pub fn learned_footfalls(&self) -> u32 {
        self.learn_count
    }
    /// Footfalls stepped since the start.
    pub fn footfalls(&self) -> u64 {
        self.footfalls
    }
}

/// What one footfall computed, for inspection and plotting.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HdeStep {
    /// ψin,i as given \[rad].
    pub heading_in_rad: f64,
    /// S_i: the walker was going straight.
    pub straight: bool,
    /// D_i, the nearest dominant direction \[rad], once the reference is known.
    pub dominant_rad: Option<f64>,
    /// E_i, the heading error against it \[rad], once the reference is known: of the
    /// correction this footfall's controller step starts from (after a roll-back).
    pub error_rad: Option<f64>,
    /// Whether the controller moved I at this footfall (straight, reference known, and
    /// abs(E) < θc, and no ramp open that HDE takes for a curve).
    pub corrected: bool,
    /// Whether a ramp is open after this footfall (see [`HdeInput`]).
    pub ramp: bool,
    /// While a ramp is open, the other explanation's correction \[rad].
    pub alternative_rad: Option<f64>,
    /// I_i, the correction \[rad].
    pub correction_rad: f64,
    /// ψ_i = ψin,i + I_i, the corrected heading \[rad], continuous.
    pub heading_rad: f64,
}

/// The Heuristic Drift Elimination filter. Configuration and state are separate; the filter
/// never allocates and cannot panic.
#[derive(Debug, Clone, PartialEq)]
pub struct Hde {
    config: HdeConfig,
    input: HdeInput,
    state: HdeState,
}

impl Hde {
    /// A filter at the start of a walk with a checked configuration, for the INS yaw
    /// ([`HdeInput::InsYaw`]; see [`Hde::with_input`]).
    pub fn new(config: HdeConfig) -> Result<Self, HdeConfigError> {
        config.validate()?;
        Ok(Self {
            config,
            input: HdeInput::InsYaw,
            state: HdeState::starting_with(config.offset_rad),
        })
    }

    /// The same filter for another kind of input heading.
    #[must_use]
    pub fn with_input(mut self, input: HdeInput) -> Self {
        self.input = input;
        self
    }

    /// Continues a walk from a saved state (for instance one restored through serde), for the
    /// INS yaw; chain [`Hde::with_input`] for another input.
    pub fn from_state(config: HdeConfig, state: HdeState) -> Result<Self, HdeConfigError> {
        let mut hde = Self::new(config)?;
        let s = &state;
        for (value, field) in [
            (s.correction_rad, "state.correction_rad"),
            (s.alternative_rad, "state.alternative_rad"),
            (s.reference_rad.unwrap_or(0.0), "state.reference_rad"),
            (s.turn_from_rad.unwrap_or(0.0), "state.turn_from_rad"),
            (s.learn_cos, "state.learn_cos"),
            (s.learn_sin, "state.learn_sin"),
        ] {
            finite(value, field)?;
        }
        if s.window.iter().any(|h| !h.is_finite()) {
            return Err(HdeConfigError::NonFinite("state.window"));
        }
        if s.before.iter().any(|h| !h.is_finite()) {
            return Err(HdeConfigError::NonFinite("state.before"));
        }
        if s.window_len as usize > MAX_WINDOW || s.window_next as usize >= MAX_WINDOW {
            return Err(HdeConfigError::TooLarge {
                field: "state.window_len",
                limit: "32 footfalls",
            });
        }
        hde.state = state;
        Ok(hde)
    }

    /// The configuration.
    pub fn config(&self) -> &HdeConfig {
        &self.config
    }

    /// What the input heading is taken to be.
    pub fn input(&self) -> HdeInput {
        self.input
    }

    /// The state after the last footfall.
    pub fn state(&self) -> &HdeState {
        &self.state
    }

    /// Back to the start of the walk (a learned reference is forgotten).
    pub fn reset(&mut self) {
        self.state = HdeState::starting_with(self.config.offset_rad);
    }

    /// One footfall: `heading_rad` is the heading at the footfall before HDE (continuous,
    /// in the track's frame). A non-finite heading is refused and the state left untouched.
    pub fn step(&mut self, heading_rad: f64) -> Result<HdeStep, StepError> {
        if !heading_rad.is_finite() {
            return Err(StepError::NonFiniteHeading);
        }
        let c = &self.config;
        let mut s = self.state;

        // The window holds the input headings, this footfall's included, and the correction
        // each of them started from.
        s.window[s.window_next as usize] = heading_rad;
        s.before[s.window_next as usize] = s.correction_rad;
        s.window_next = (s.window_next + 1) % MAX_WINDOW as u32;
        s.window_len = (s.window_len + 1).min(MAX_WINDOW as u32);
        let steady = s.window_len >= c.straight_window
            && spread(&s, c.straight_window) <= c.straight_threshold_rad;
        let was_steady = s.straight_run > 0;
        s.straight_run = if steady {
            s.straight_run.saturating_add(1)
        } else {
            0
        };
        // The headings of a straight run are the run's footfalls and the W − 1 before the
        // first, which the spread test saw too; the curve test needs M of them.
        let run_headings = s.straight_run.saturating_add(c.straight_window - 1);
        let curving = steady
            && c.curve_window != 0
            && run_headings >= c.curve_window
            && libm::fabs(slope(&s, c.curve_window)) > c.curve_rate_rad;
        let straight = steady && !curving;
        s.clean_run = if straight {
            s.clean_run.saturating_add(1)
        } else {
            0
        };
        if s.ramp {
            // A corner: the heading after the footfalls that failed the spread test differs
            // from the one before them by more than θs (one wild footfall does not).
            if !steady && was_steady {
                s.turn_from_rad =
                    Some(s.window[(s.window_next as usize + MAX_WINDOW - 2) % MAX_WINDOW]);
            } else if steady && let Some(from) = s.turn_from_rad.take() {
                s.turned |= libm::fabs(heading_rad - from) > c.straight_threshold_rad;
            }
        }
        let curve_first = self.input == HdeInput::DriftCorrected;
        // How far the drift explanation of a ramp may be from the curve explanation when HDE
        // acts on the curve: beyond Δ/2 − θc it could have been carried into the capture of
        // the neighbouring direction.
        let reach = 0.5 * c.spacing_rad - c.capture_rad;
        if curving && !s.ramp {
            // The ramp may have begun with the oldest of the M headings the slope was fitted
            // to: the curve explanation is the correction from before that footfall, the
            // drift explanation the one the controller made since.
            let oldest =
                (s.window_next as usize + MAX_WINDOW - c.curve_window as usize) % MAX_WINDOW;
            s.ramp = true;
            s.turned = false;
            s.turn_from_rad = None;
            if curve_first {
                let rolled_back = s.before[oldest];
                s.alternative_rad = s
                    .correction_rad
                    .clamp(rolled_back - reach, rolled_back + reach);
                s.correction_rad = rolled_back;
            } else {
                s.alternative_rad = s.before[oldest];
            }
        }

        // Straight for M footfalls, or straight after a corner (a corner ends any curve): the
        // ramp is over.
        let ramp_over = s.ramp && (s.clean_run >= c.curve_window || (s.turned && straight));

        if s.reference_rad.is_none() && straight {
            learn(&mut s, heading_rad, c);
        }

        let (dominant_rad, error_rad, corrected) = match s.reference_rad {
            Some(reference) => {
                let spacing = c.spacing_rad;
                let error_of = |correction: f64| {
                    let before = heading_rad + correction;
                    let dominant =
                        reference + spacing * libm::round((before - reference) / spacing);
                    (dominant, before - dominant)
                };
                // SIGN(E)·min(i_c, |E|) is E clamped to ±i_c.
                let step_of = |error: f64| error.clamp(-c.ic_rad, c.ic_rad);
                let captured = |error: f64| libm::fabs(error) < c.capture_rad;
                let (dominant, error) = error_of(s.correction_rad);
                let mut corrected = false;
                if s.ramp && curve_first {
                    // The drift explanation goes on being corrected, within its reach.
                    let (_, e) = error_of(s.alternative_rad);
                    if straight && captured(e) {
                        s.alternative_rad = (s.alternative_rad - step_of(e))
                            .clamp(s.correction_rad - reach, s.correction_rad + reach);
                    }
                } else if straight && captured(error) {
                    s.correction_rad -= step_of(error);
                    corrected = true;
                }
                if ramp_over {
                    // The walk shows which explanation was right: the one acted on stays
                    // unless it has lost the dominant directions and the other one holds
                    // them.
                    let (_, e) = error_of(s.correction_rad);
                    let (_, e_other) = error_of(s.alternative_rad);
                    if !captured(e) && captured(e_other) {
                        s.correction_rad = s.alternative_rad;
                    }
                }
                (Some(dominant), Some(error), corrected)
            }
            None => (None, None, false),
        };
        if ramp_over {
            s.ramp = false;
        }
        let heading = heading_rad + s.correction_rad;
        if !heading.is_finite() || !s.alternative_rad.is_finite() {
            return Err(StepError::NonFiniteHeading);
        }
        s.footfalls = s.footfalls.saturating_add(1);
        self.state = s;
        Ok(HdeStep {
            heading_in_rad: heading_rad,
            straight,
            dominant_rad,
            error_rad,
            corrected,
            ramp: s.ramp,
            alternative_rad: s.alternative_rad(),
            correction_rad: s.correction_rad,
            heading_rad: heading,
        })
    }
}

/// max − min of the newest `w` headings in the window (`w` ≤ the number held).
fn spread(s: &HdeState, w: u32) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..w as usize {
        let h = s.window[(s.window_next as usize + MAX_WINDOW - 1 - k) % MAX_WINDOW];
        lo = lo.min(h);
        hi = hi.max(h);
    }
    hi - lo
}

/// The least-squares slope of the newest `m` headings against their footfall number
/// \[rad per footfall] (`m` ≥ 2 and ≤ the number held).
fn slope(s: &HdeState, m: u32) -> f64 {
    // x = 0 for the newest, −1, −2, … for older ones; centred on x̄ = −(m − 1)/2, so
    // Σ(x − x̄)² = m(m² − 1)/12. Headings are taken relative to the newest, so a walk many
    // turns from 0 loses no precision.
    let newest = s.window[(s.window_next as usize + MAX_WINDOW - 1) % MAX_WINDOW];
    let mf = f64::from(m);
    let mean_x = -(mf - 1.0) / 2.0;
    let mut sxy = 0.0;
    for k in 0..m as usize {
        let h = s.window[(s.window_next as usize + MAX_WINDOW - 1 - k) % MAX_WINDOW] - newest;
        sxy += (-(k as f64) - mean_x) * h;
    }
    sxy / (mf * (mf * mf - 1.0) / 12.0)
}

/// One straight footfall towards the reference; sets it once L have been collected.
fn learn(s: &mut HdeState, heading_rad: f64, c: &HdeConfig) {
    let k = TAU / c.spacing_rad;
    // The heading is continuous and may be many turns from 0; reducing it modulo the
    // spacing first keeps k·ψ small, so the sine and cosine stay accurate.
    let reduced = heading_rad - c.spacing_rad * libm::floor(heading_rad / c.spacing_rad);
    s.learn_cos += libm::cos(k * reduced);
    s.learn_sin += libm::sin(k * reduced);
    s.learn_count += 1;
    if s.learn_count < c.learn_footfalls {
        return;
    }
    let n = f64::from(s.learn_count);
    let resultant = libm::hypot(s.learn_cos, s.learn_sin) / n;
    if resultant >= LEARN_MIN_RESULTANT {
        s.reference_rad = Some(libm::atan2(s.learn_sin, s.learn_cos) / k);
    }
    s.learn_cos = 0.0;
    s.learn_sin = 0.0;
    s.learn_count = 0;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_valid() {
        assert_eq!(HdeConfig::default().validate(), Ok(()));
    }

    #[test]
    fn each_bad_field_is_named() {
        let ok = HdeConfig::default();
        let cases = [
            (
                HdeConfig {
                    spacing_rad: 0.0,
                    ..ok
                },
                HdeConfigError::NotPositive("spacing_rad"),
            ),
            (
                HdeConfig {
                    spacing_rad: 7.0,
                    ..ok
                },
                HdeConfigError::TooLarge {
                    field: "spacing_rad",
                    limit: "a full turn",
                },
            ),
            (
                HdeConfig {
                    offset_rad: Some(f64::NAN),
                    ..ok
                },
                HdeConfigError::NonFinite("offset_rad"),
            ),
            (
                HdeConfig {
                    ic_rad: -1e-9,
                    ..ok
                },
                HdeConfigError::Negative("ic_rad"),
            ),
            (
                HdeConfig {
                    straight_window: 1,
                    ..ok
                },
                HdeConfigError::TooSmall {
                    field: "straight_window",
                    limit: "2 footfalls",
                },
            ),
            (
                HdeConfig {
                    straight_window: 33,
                    ..ok
                },
                HdeConfigError::TooLarge {
                    field: "straight_window",
                    limit: "32 footfalls",
                },
            ),
            (
                HdeConfig {
                    straight_threshold_rad: -0.1,
                    ..ok
                },
                HdeConfigError::Negative("straight_threshold_rad"),
            ),
            (
                HdeConfig {
                    capture_rad: 0.0,
                    ..ok
                },
                HdeConfigError::NotPositive("capture_rad"),
            ),
            (
                HdeConfig {
                    capture_rad: 0.8,
                    ..ok
                },
                HdeConfigError::TooLarge {
                    field: "capture_rad",
                    limit: "half the spacing",
                },
            ),
            (
                HdeConfig {
                    learn_footfalls: 0,
                    ..ok
                },
                HdeConfigError::TooSmall {
                    field: "learn_footfalls",
                    limit: "1 footfall",
                },
            ),
        ];
        for (config, expected) in cases {
            assert_eq!(config.validate(), Err(expected));
            assert_eq!(Hde::new(config), Err(expected));
        }
    }
}
