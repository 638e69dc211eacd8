//! The look: from two aircraft states to the target's projected area along the line of sight
//! and the target's direction in the observer's cockpit (spec `visual-acquisition.md` §1.3,
//! §3.2).
//!
//! * [`Pose`] — one aircraft: NED position ft, NED velocity ft/s, attitude (ψ, θ, φ) rad, with
//!   its NED → body matrix computed once. DEGAS ENU states (`n_ft, e_ft, h_ft`) via
//!   [`Pose::degas_enu`]. Non-finite components are a [`StateError`]. [`Kinematics`] is the
//!   same state without the matrix (step endpoints; [`Pose::midpoint_of`] builds one DCM).
//! * [`Look::between`] — slant range, closure rate, (a) the viewer direction in the
//!   **target's** body frame → (az, el) for the area lookup, (b) bearing and elevation of the
//!   target in the **observer's** body frame for the FOV and the scan.
//! * [`AreaLookup`] — bilinear interpolation on the table grid, azimuth periodic (the az = 360
//!   column closes the seam), elevation clamped to [−90, 90], pole rows by [`PoleRows`]
//!   (row mean by default). [`AreaLookup::area_ft2_body`] looks up straight from a body-frame
//!   line of sight.
//! * [`angles`] — az/el and bearing/elevation forms with the branch-free atan2 of
//!   [`crate::math::fast_trig`] (≤ 2 ulp from libm).
//! * [`batch`] — the same geometry for [`batch::CHUNK`] looks at a time, bit-identical to the
//!   scalar path: [`batch::step_pair_looks`] (a track's looks at every step midpoint), at the
//!   instruction-set level of [`crate::math::dispatch`] (AVX2/AVX-512 when detected).
//!
//! Departure from DEGAS (§2.2–2.3, Q4/Q5/Q8/Q9): DEGAS looks the area up at the compass
//! bearing ownship → intruder in local-level axes, nearest-neighbour without azimuth wrap,
//! ignoring both attitudes, and uses the same angles for the FOV test. Here both frames are
//! body frames and the lookup is bilinear with wrap.
//!
//! ```
//! use seebeseen::look::{AreaLookup, Look, PoleRows, Pose};
//! use seebeseen::math::{Attitude, Vec3};
//! use seebeseen::tables::{AreaTable, AzElGrid};
//! let g = AzElGrid::default();
//! let table = AreaTable::new(g, g.cells().map(|(_, el)| 100.0 + el.abs()).collect()).unwrap();
//! let lookup = AreaLookup::new(&table, PoleRows::RowMean);
//! let own = Pose::at(Vec3::new(0.0, 0.0, -1000.0), Attitude::default()).unwrap();
//! let tgt = Pose::at(Vec3::new(6076.0, 0.0, 0.0), Attitude::new(std::f64::consts::PI, 0.0, 0.0)).unwrap();
//! let look = Look::between(&own, &tgt);
//! let a_ft2 = lookup.area_ft2(look.view_az_deg, look.view_el_deg);
//! assert!((look.view_el_deg - 9.346).abs() < 1e-3 && (a_ft2 - 109.346).abs() < 1e-3);
//! ```

pub mod angles;
pub mod batch;
mod geometry;
mod lookup;
mod pose;

pub use geometry::Look;
pub use lookup::{AreaLookup, PoleRows};
pub use pose::{Kinematics, Pose, StateError};
