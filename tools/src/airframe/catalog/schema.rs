//! Catalogue schema: one [`Entry`] per airframe type, every figure a [`Sourced`] value.

use serde::Deserialize;

/// A figure with the label of where it came from.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sourced<T> {
    /// The value (unit in the key name).
    pub value: T,
    /// Dataset label or `estimate: …`.
    pub source: String,
}

impl<T> Sourced<T> {
    /// True when the figure is a project estimate rather than a published or dataset value.
    pub fn is_estimate(&self) -> bool {
        self.source.starts_with("estimate")
    }
}

/// Airframe class: the encounter-model class of `3ds_encmdl.csv` for the 177 DEGAS types, or
/// one of the small uncrewed classes added here (not in the DEGAS set).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Class {
    /// Fixed wing, single engine.
    Fwse,
    /// Fixed wing, multi engine.
    Fwme,
    /// Rotorcraft.
    Rotor,
    /// Unmanned aircraft (DEGAS class: RQ-1, RQ-4A).
    Uas,
    /// Small multirotor UAS (quadcopter: body, arms, motor pods, legs, rotor blades).
    #[serde(rename = "uas-rotor")]
    UasRotor,
    /// Small fixed-wing UAS (tailless swept wing with wingtip fins, pusher, no gear).
    #[serde(rename = "uas-fixed")]
    UasFixed,
}

/// Engine type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EngineType {
    /// Piston engine with propeller.
    Piston,
    /// Turboprop.
    Turboprop,
    /// Jet (turbofan or turbojet).
    Jet,
    /// Turboshaft (rotorcraft, tiltrotor).
    Turboshaft,
    /// Electric motors (multirotor UAS).
    Electric,
}

/// Vertical position of the wing on the fuselage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WingPosition {
    /// On top of the fuselage.
    High,
    /// Under the fuselage.
    Low,
    /// Through the middle.
    Mid,
    /// No wing.
    None,
}

/// Tail configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum TailType {
    /// Horizontal tail on the fuselage or fin root.
    #[serde(rename = "conventional")]
    Conventional,
    /// Horizontal tail on top of the fin.
    #[serde(rename = "T")]
    T,
    /// Horizontal tail part-way up the fin.
    #[serde(rename = "cruciform")]
    Cruciform,
    /// Two inclined surfaces.
    #[serde(rename = "V")]
    V,
    /// Two or more vertical fins.
    #[serde(rename = "twin")]
    Twin,
    /// No tail surfaces.
    #[serde(rename = "none")]
    None,
    /// No horizontal tail; a vertical fin on each wing tip (tailless UAS, class `uas-fixed`).
    #[serde(rename = "wingtip-fins")]
    WingtipFins,
}

/// Where the engines sit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum EnginePlacement {
    /// Tractor engine in the nose.
    #[serde(rename = "nose")]
    Nose,
    /// Nacelles on or in the wing.
    #[serde(rename = "wing")]
    Wing,
    /// Jet pods on pylons under the wing.
    #[serde(rename = "underwing-pods")]
    UnderwingPods,
    /// On the sides of or inside the rear fuselage.
    #[serde(rename = "fuselage-rear")]
    FuselageRear,
    /// In the fin base.
    #[serde(rename = "tail")]
    Tail,
    /// Under-wing pods plus one in the fin base (DC-10, MD-11).
    #[serde(rename = "underwing-pods+tail")]
    UnderwingPodsTail,
    /// Rear-fuselage pods plus one in the tail (727, Falcon 50/900).
    #[serde(rename = "fuselage-rear+tail")]
    FuselageRearTail,
    /// No separately placed engine (helicopters).
    #[serde(rename = "none")]
    None,
    /// One motor at the end of each arm (multirotor, class `uas-rotor`).
    #[serde(rename = "arms")]
    Arms,
}

/// Landing gear kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LandingGear {
    /// Fixed wheels, always in the mesh.
    Fixed,
    /// Retractable wheels, retracted in the default (in-flight) mesh.
    Retractable,
    /// Skids (rotorcraft; multirotor: a foot tube joining the two legs of each side).
    Skids,
    /// No landing gear (catapult-launched, hook-recovered UAS).
    None,
}

/// Wheel arrangement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GearLayout {
    /// Nose wheel and two mains (default).
    Tricycle,
    /// Two mains and a tail wheel.
    Tailwheel,
    /// Main wheels on the centreline (U-2, B-52).
    Bicycle,
}

/// Rotorcraft yaw control.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AntiTorque {
    /// Open tail rotor (default).
    TailRotor,
    /// Ducted fan in the fin.
    Fenestron,
    /// No tail rotor (MD NOTAR).
    Notar,
    /// Tandem main rotors.
    Tandem,
}

/// Engine installations that differ from what `engine_placement` implies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EngineInstallation {
    /// Inside the fuselage or wing: no nacelle.
    Internal,
    /// Pusher propeller at the tail.
    PusherPropeller,
    /// One nacelle on top of the rear fuselage.
    DorsalPod,
    /// Pods on the upper rear fuselage.
    UpperRearPods,
}

/// One airframe type of the catalogue.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// Lower-case type designator; the mesh is `models/<icao>.obj`.
    pub icao: String,
    /// Encounter-model class.
    pub class: Class,
    /// Manufacturer as in the source record.
    pub manufacturer: String,
    /// Model as in the source record.
    pub model: String,
    /// Row confidence of the dataset (`high`, `medium`, `low`).
    pub confidence: String,
    /// Dataset notes.
    #[serde(default)]
    pub notes: Option<String>,
    /// Engine type.
    pub engine_type: Sourced<EngineType>,
    /// Number of engines.
    pub num_engines: Sourced<u32>,
    /// Span of the basic wing (without winglets), ft. Required for fixed wing.
    #[serde(default)]
    pub wingspan_ft: Option<Sourced<f64>>,
    /// Overall length, ft (rotorcraft: rotors turning; multirotor: unfolded, without
    /// propellers).
    pub length_ft: Sourced<f64>,
    /// Height on the ground with the gear extended, ft (rotorcraft: overall; multirotor:
    /// unfolded, without propellers; no landing gear: bounding-box height in flight).
    pub height_ft: Sourced<f64>,
    /// Reference (gross) wing area, trapezoid tip to tip through the fuselage, ft².
    #[serde(default)]
    pub wing_area_ft2: Option<Sourced<f64>>,
    /// Maximum fuselage (cabin) width, ft.
    pub fuselage_width_ft: Sourced<f64>,
    /// Maximum fuselage (cabin) height, ft.
    pub fuselage_height_ft: Sourced<f64>,
    /// Fuselage length without rotors, ft (required for rotorcraft; multirotor: the central
    /// body).
    #[serde(default)]
    pub fuselage_length_ft: Option<Sourced<f64>>,
    /// Quarter-chord sweep, deg (negative = forward). Required for fixed wing.
    #[serde(default)]
    pub wing_sweep_deg: Option<Sourced<f64>>,
    /// Main rotor (or proprotor) diameter, ft; multirotor: the diameter of each rotor
    /// (propeller).
    #[serde(default)]
    pub rotor_diameter_ft: Option<Sourced<f64>>,
    /// Blades per main rotor (or proprotor, or multirotor propeller).
    #[serde(default)]
    pub main_rotor_blades: Option<Sourced<u32>>,
    /// Multirotor diagonal wheelbase: distance between the axes of two diagonally opposite
    /// motors, ft (required for class `uas-rotor`).
    #[serde(default)]
    pub diagonal_wheelbase_ft: Option<Sourced<f64>>,
    /// Wing position. Required for fixed wing.
    #[serde(default)]
    pub wing_position: Option<Sourced<WingPosition>>,
    /// Tail configuration.
    pub tail_type: Sourced<TailType>,
    /// Engine placement.
    pub engine_placement: Sourced<EnginePlacement>,
    /// Landing gear.
    pub landing_gear: Sourced<LandingGear>,
    /// Span including winglets, ft.
    #[serde(default)]
    pub wingspan_with_winglets_ft: Option<Sourced<f64>>,
    /// Overall width when something outside the wing sets it (V-22 proprotors), ft;
    /// multirotor: the unfolded width without propellers (required for class `uas-rotor`).
    #[serde(default)]
    pub overall_span_ft: Option<Sourced<f64>>,
    /// Overall bounding-box height when it differs from `height_ft` (V-22 in airplane mode), ft.
    #[serde(default)]
    pub overall_height_ft: Option<Sourced<f64>>,
    /// Fin tip height above ground when it differs from `height_ft`, ft.
    #[serde(default)]
    pub tail_height_ft: Option<Sourced<f64>>,
    /// Tiltrotor (wingtip nacelles with proprotors; airplane mode).
    #[serde(default)]
    pub tiltrotor: Option<Sourced<bool>>,
    /// Flying wing: no fuselage or tail, cranked planform.
    #[serde(default)]
    pub flying_wing: Option<Sourced<bool>>,
    /// Delta wing (taper ≈ 0.1).
    #[serde(default)]
    pub delta_wing: Option<Sourced<bool>>,
    /// Stretched upper deck over the forward fuselage (747).
    #[serde(default)]
    pub upper_deck: Option<Sourced<bool>>,
    /// Rotodome diameter, ft (E-2, E-767).
    #[serde(default)]
    pub rotodome_diameter_ft: Option<Sourced<f64>>,
    /// Rotorcraft stub-wing span, ft.
    #[serde(default)]
    pub stub_wing_span_ft: Option<Sourced<f64>>,
    /// Wingtip fuel tanks.
    #[serde(default)]
    pub tip_tanks: Option<Sourced<bool>>,
    /// Strut-braced wing.
    #[serde(default)]
    pub wing_struts: Option<Sourced<bool>>,
    /// Rotorcraft yaw control (default tail rotor).
    #[serde(default)]
    pub anti_torque: Option<Sourced<AntiTorque>>,
    /// Wheel arrangement (default tricycle).
    #[serde(default)]
    pub gear_layout: Option<Sourced<GearLayout>>,
    /// Inverted V tail (RQ-1).
    #[serde(default)]
    pub tail_inverted: Option<Sourced<bool>>,
    /// Engine installation override.
    #[serde(default)]
    pub engine_installation: Option<Sourced<EngineInstallation>>,
}

fn flag(f: &Option<Sourced<bool>>) -> bool {
    f.as_ref().is_some_and(|s| s.value)
}

impl Entry {
    /// Rotorcraft (class `rotor`).
    pub fn is_rotorcraft(&self) -> bool {
        self.class == Class::Rotor
    }
    /// Multirotor UAS (class `uas-rotor`).
    pub fn is_multirotor(&self) -> bool {
        self.class == Class::UasRotor
    }
    /// Small fixed-wing UAS (class `uas-fixed`).
    pub fn is_small_fixed_wing(&self) -> bool {
        self.class == Class::UasFixed
    }
    /// Tiltrotor flag.
    pub fn is_tiltrotor(&self) -> bool {
        flag(&self.tiltrotor)
    }
    /// Flying-wing flag.
    pub fn is_flying_wing(&self) -> bool {
        flag(&self.flying_wing)
    }
    /// Delta-wing flag.
    pub fn is_delta(&self) -> bool {
        flag(&self.delta_wing)
    }
    /// Upper-deck flag.
    pub fn has_upper_deck(&self) -> bool {
        flag(&self.upper_deck)
    }
    /// Tip-tank flag.
    pub fn has_tip_tanks(&self) -> bool {
        flag(&self.tip_tanks)
    }
    /// Wing-strut flag.
    pub fn has_wing_struts(&self) -> bool {
        flag(&self.wing_struts)
    }
    /// Inverted-V flag.
    pub fn has_inverted_tail(&self) -> bool {
        flag(&self.tail_inverted)
    }
    /// Wheel arrangement (default tricycle).
    pub fn gear_layout(&self) -> GearLayout {
        self.gear_layout.as_ref().map_or(GearLayout::Tricycle, |g| g.value)
    }
    /// Yaw control (default tail rotor).
    pub fn anti_torque(&self) -> AntiTorque {
        self.anti_torque.as_ref().map_or(AntiTorque::TailRotor, |a| a.value)
    }
    /// Engine installation override.
    pub fn installation(&self) -> Option<EngineInstallation> {
        self.engine_installation.as_ref().map(|e| e.value)
    }
    /// Expected bounding-box width, ft: `overall_span_ft`, else the winglet span, else the
    /// wing span; rotorcraft: the rotor diameter; multirotor: `overall_span_ft` (without
    /// propellers).
    pub fn expected_span_ft(&self) -> f64 {
        if let Some(o) = &self.overall_span_ft {
            return o.value;
        }
        if self.is_rotorcraft() {
            return self.rotor_diameter_ft.as_ref().map_or(0.0, |d| d.value);
        }
        let span = self.wingspan_ft.as_ref().map_or(0.0, |s| s.value);
        self.wingspan_with_winglets_ft.as_ref().map_or(span, |w| w.value.max(span))
    }
}
