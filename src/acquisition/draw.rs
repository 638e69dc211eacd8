//! What an observer does after an acquisition ([`PostAcquisition`]) and how each step's
//! acquisition is drawn ([`Draw`]); both are named choices of experiments and flags
//! (`latch|track-while-in-fov`, `per-step|degas-cumulative`).

use super::choice::named_choice;

/// What happens after an acquisition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PostAcquisition {
    /// Acquired for good (Andrews; default; DEGAS-spec name `LatchForever`).
    #[default]
    Latch,
    /// The track is lost on the first step with the target outside the field of view of
    /// every searching seat; re-acquisition needs a new event (the study; DEGAS
    /// `DropWhenOutOfFov`).
    TrackWhileInFov,
}

named_choice!(PostAcquisition { Latch => "latch", TrackWhileInFov => "track-while-in-fov" });

/// How each step's acquisition is drawn (spec §1.4, §2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Draw {
    /// Correct: acquire when U_k < p_k = 1 − exp(−∫_step λ dt), U_k independent per step
    /// (default).
    #[default]
    PerStep,
    /// The DEGAS quirk (Q22), for sensitivity runs only: a fresh U_k every step compared with
    /// the *cumulative* P(t_k) = 1 − exp(−Λ(t_k)), Λ the hazard integrated since the start. The
    /// chance of acquisition by step n becomes 1 − Π(1 − P_k): it grossly over-detects
    /// whenever P is not ≈ 0, so acquisitions come much earlier than the Andrews model says.
    ///
    /// Gated as `VisualAqSurveillanceBlock_devAlt` gates its draw (spec §2.6–2.7): no draw and
    /// no acquisition in a step with the target outside the field of view of every searching
    /// seat or beyond RLIM (≤ R), where the block's PACQ is 0 or its detection is masked by
    /// inFOV. With [`PostAcquisition::TrackWhileInFov`] the track state then follows the
    /// block's isValid_k = inFOV_k ∧ (isValid_{k−1} ∨ detected_k). What the mode does *not*
    /// reproduce: the block's PACQ itself (a forward rectangle sum from RNG2 = RNG − RDOT·t2 in
    /// mixed units, Q7 and Q14–Q19, which is 0 at every range ≥ 1 ft with the default t2 = 0),
    /// its compass-bearing and horizontal-range geometry (Q3–Q5, Q8, Q9, Q13), PL/PR as
    /// booleans (Q11) and one uniform sequence per seed for every encounter (Q21). Here Λ is
    /// the Andrews hazard with body-frame angles, slant range and consistent units, so the mode
    /// isolates the draw; [`crate::acquisition::degas_compat`] is the block quirk by quirk.
    DegasCumulative,
}

named_choice!(Draw { PerStep => "per-step", DegasCumulative => "degas-cumulative" });
