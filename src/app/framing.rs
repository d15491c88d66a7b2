//! How each arm pane frames the plane from frame to frame: the box of what
//! matters in it (see [`super::focus`]) with a margin, each side moved out
//! at once when the arm would cross it (a little beyond, so that it moves
//! rarely) and eased back slowly when it has room to spare, so the picture
//! neither cuts the arm off nor jumps back and forth; the user's zoom on top; and the arrows'
//! scale, which changes only in round steps and only when the arrows have
//! become far too long or too short.

use super::viewport::Bounds;

/// The panes that show the plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pane {
    /// The arm (in reaching too), or the first run's side by side.
    Arm,
    /// The second run's arm, side by side.
    Partner,
    /// The do-be map.
    DoBe,
    /// The don't-be units.
    DontBe,
}

/// What a zoom key or a wheel notch asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lens {
    /// Closer.
    In,
    /// Further.
    Out,
    /// Back to the fitted box.
    Fit,
}

/// The margin round what matters, as a share of its larger side.
const MARGIN: f64 = 0.08;
/// How far beyond what is needed the box grows, as a share of the larger side.
/// Small: at the default pace a view comes every 33 iterations and the arm
/// is somewhere else in each, so room kept "for the next step" is room the
/// arm has already left (tests/it/arm_pane.rs measures the running pane).
const SLACK: f64 = 0.03;
/// The share of the way back it eases in one view: a box grown for a far
/// swing is back within a third of a second at 30 views a second, in steps
/// no larger than this share of the excess, so it shrinks without jumping.
const EASE: f64 = 0.3;
/// The most a side moves in one view as it eases back, as a share of the
/// box's larger side: a box left far too roomy (a wide swing, the zoom's
/// fit) closes in over many views instead of in one lurch.
const EASE_MOST: f64 = 0.05;
/// One zoom step, and the zoom's limits.
const ZOOM_STEP: f64 = 1.25;
const ZOOM_LIMITS: (f64, f64) = (0.25, 16.0);

/// The longest arrow drawn, as a share of the box's larger side.
const ARROW_SHARE: f64 = 0.15;
/// The scale is kept while the longest arrow stays within these shares.
const ARROW_BAND: (f64, f64) = (0.04, 0.4);

/// One pane's framing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    /// The box shown, once a view has been followed.
    shown: Option<Bounds>,
    /// The user's zoom: above 1 closer.
    zoom: f64,
    /// The arrows' scale, once arrows have been drawn.
    scale: Option<f64>,
}

impl Default for Framing {
    fn default() -> Self {
        Self {
            shown: None,
            zoom: 1.0,
            scale: None,
        }
    }
}

impl Framing {
    /// Take in the box of what matters in the newest view, side by side:
    /// a side the target crosses moves out at once to the margin and the
    /// slack beyond it; a side more than the slack beyond the margin eases
    /// in; any other stays where it is.
    pub fn follow(&mut self, target: &Bounds) {
        let want = with_margin(target, MARGIN);
        let slack = SLACK * larger_side(&want);
        let Some(shown) = self.shown else {
            self.shown = Some(want);
            return;
        };
        let most = EASE_MOST * larger_side(&shown);
        let side = |at: f64, crossed: bool, wanted: f64, out: f64| {
            let loose = wanted + out * slack;
            if crossed {
                loose
            } else if (at - wanted) * out > slack {
                at + (EASE * (loose - at)).clamp(-most, most)
            } else {
                at
            }
        };
        self.shown = Some(Bounds {
            x: [
                side(shown.x[0], target.x[0] < shown.x[0], want.x[0], -1.0),
                side(shown.x[1], target.x[1] > shown.x[1], want.x[1], 1.0),
            ],
            y: [
                side(shown.y[0], target.y[0] < shown.y[0], want.y[0], -1.0),
                side(shown.y[1], target.y[1] > shown.y[1], want.y[1], 1.0),
            ],
        });
    }

    /// The box to draw for `target`: the one followed so far (the target's
    /// own with its margin before any), zoomed.
    pub fn bounds(&self, target: &Bounds) -> Bounds {
        let box_ = self.shown.unwrap_or_else(|| with_margin(target, MARGIN));
        if self.zoomed() {
            box_.scaled(1.0 / self.zoom)
        } else {
            box_
        }
    }

    /// Take in the newest arrows, `longest` the longest force, `target`
    /// what the pane frames.
    pub fn follow_arrows(&mut self, longest: f64, target: &Bounds) {
        self.scale = self.arrow_scale(longest, target).or(self.scale);
    }

    /// The arrows' scale for forces up to `longest` long in the box of
    /// `target`: the one in use while the longest arrow stays in the band,
    /// else a new round one; none when nothing pushes or pulls.
    pub fn arrow_scale(&self, longest: f64, target: &Bounds) -> Option<f64> {
        if !(longest.is_finite() && longest > 1e-12) {
            return None;
        }
        let side = larger_side(&self.bounds(target));
        let share = |s: f64| s * longest / side;
        match self.scale {
            Some(s) if (ARROW_BAND.0..=ARROW_BAND.1).contains(&share(s)) => Some(s),
            _ => round_down(ARROW_SHARE * side / longest),
        }
    }

    /// Zoom in, out, or back to the fit.
    pub fn lens(&mut self, lens: Lens) {
        match lens {
            Lens::In => self.zoom = (self.zoom * ZOOM_STEP).min(ZOOM_LIMITS.1),
            Lens::Out => self.zoom = (self.zoom / ZOOM_STEP).max(ZOOM_LIMITS.0),
            Lens::Fit => *self = Self::default(),
        }
    }

    /// Whether the user has zoomed.
    pub fn zoomed(&self) -> bool {
        (self.zoom - 1.0).abs() > 1e-9
    }
}

/// Every pane's framing.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Frames {
    /// The arm pane (the first run's side by side).
    pub arm: Framing,
    /// The second run's arm pane.
    pub partner: Framing,
    /// The do-be map.
    pub do_be: Framing,
    /// The don't-be units.
    pub dont_be: Framing,
}

impl Frames {
    /// One pane's framing.
    pub fn of(&self, pane: Pane) -> &Framing {
        match pane {
            Pane::Arm => &self.arm,
            Pane::Partner => &self.partner,
            Pane::DoBe => &self.do_be,
            Pane::DontBe => &self.dont_be,
        }
    }

    /// One pane's framing, to change.
    pub fn of_mut(&mut self, pane: Pane) -> &mut Framing {
        match pane {
            Pane::Arm => &mut self.arm,
            Pane::Partner => &mut self.partner,
            Pane::DoBe => &mut self.do_be,
            Pane::DontBe => &mut self.dont_be,
        }
    }

    /// Zoom every pane alike (the zoom keys).
    pub fn lens_all(&mut self, lens: Lens) {
        for pane in [Pane::Arm, Pane::Partner, Pane::DoBe, Pane::DontBe] {
            self.of_mut(pane).lens(lens);
        }
    }
}

fn larger_side(b: &Bounds) -> f64 {
    let (w, h) = b.span();
    w.max(h).max(f64::MIN_POSITIVE)
}

fn with_margin(b: &Bounds, share: f64) -> Bounds {
    b.grown(share * larger_side(b))
}

/// The largest of 1, 2 and 5 times a power of ten at most `raw`.
fn round_down(raw: f64) -> Option<f64> {
    if !(raw.is_finite() && raw > 0.0) {
        return None;
    }
    let mag = 10f64.powf(raw.log10().floor());
    [5.0, 2.0, 1.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s <= raw * (1.0 + 1e-12))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Bounds {
        Bounds {
            x: [0.0, 1.0],
            y: [0.0, 1.0],
        }
    }

    fn shifted(b: &Bounds, dx: f64) -> Bounds {
        Bounds {
            x: [b.x[0] + dx, b.x[1] + dx],
            y: b.y,
        }
    }

    #[test]
    fn the_box_never_cuts_off_what_matters_and_rarely_moves() {
        let mut f = Framing::default();
        f.follow(&unit());
        let first = f.bounds(&unit());
        assert!(first.contains(&unit()));
        // Small wanderings inside the margin change nothing.
        f.follow(&shifted(&unit(), 0.02));
        assert_eq!(f.bounds(&unit()), first);
        // Leaving the box grows it at once, with room to spare.
        let far = shifted(&unit(), 0.5);
        f.follow(&far);
        let grown = f.bounds(&far);
        assert!(grown.contains(&far) && grown.contains(&unit()));
        f.follow(&shifted(&far, 0.02));
        let next = f.bounds(&far);
        assert_eq!(next.x[1], grown.x[1], "the slack absorbs the next step");
        assert!(
            next.x[0] > grown.x[0] && next.contains(&shifted(&far, 0.02)),
            "the far side eases in"
        );
    }

    #[test]
    fn a_roomy_box_eases_back_without_jumping() {
        let mut f = Framing::default();
        f.follow(&unit().grown(3.0));
        let mut last = f.bounds(&unit());
        for _ in 0..200 {
            f.follow(&unit());
            let now = f.bounds(&unit());
            assert!(now.contains(&unit()));
            assert!(last.area() - now.area() < 0.2 * last.area(), "no jump");
            last = now;
        }
        assert!(last.area() < 2.5 * with_margin(&unit(), MARGIN).area());
    }

    #[test]
    fn the_arrow_scale_moves_in_round_steps_and_only_when_far_off() {
        let mut f = Framing::default();
        f.follow(&unit());
        f.follow_arrows(0.01, &unit());
        let s = f.scale.unwrap();
        assert!([1.0, 2.0, 5.0].contains(&(s / 10f64.powf(s.log10().floor())).round()));
        for longest in [0.005, 0.02, 0.04, 0.008] {
            f.follow_arrows(longest, &unit());
            assert_eq!(f.scale, Some(s), "{longest} keeps the scale");
        }
        f.follow_arrows(1.0, &unit());
        assert!(f.scale.unwrap() < s / 10.0);
        f.follow_arrows(0.0, &unit());
        assert!(f.scale.is_some(), "no force keeps the scale for next time");
        assert_eq!(f.arrow_scale(0.0, &unit()), None);
    }

    #[test]
    fn zoom_closes_in_and_fit_starts_again() {
        let mut f = Framing::default();
        f.follow(&unit());
        let fitted = f.bounds(&unit());
        f.lens(Lens::In);
        assert!(f.zoomed() && f.bounds(&unit()).area() < fitted.area());
        f.lens(Lens::Out);
        f.lens(Lens::Out);
        assert!(f.bounds(&unit()).area() > fitted.area());
        f.lens(Lens::Fit);
        assert_eq!(f, Framing::default());
    }
}
