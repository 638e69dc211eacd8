//! A small 3-vector in DAIDALUS's local frame: x East, y North, z up (SI units).
//!
//! Kept apart from [`crate::math::Vec3`] (NED, nalgebra) because every DAIDALUS quantity
//! splits into a horizontal 2-D part and a vertical scalar, and the band search evaluates
//! millions of these small operations.

/// East, North, Up components (m or m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vect3 {
    /// East.
    pub x: f64,
    /// North.
    pub y: f64,
    /// Up.
    pub z: f64,
}

impl Vect3 {
    /// Builds a vector.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }
    /// `self + t·v` (linear projection of a position).
    pub fn linear(self, v: Self, t: f64) -> Self {
        Self::new(self.x + t * v.x, self.y + t * v.y, self.z + t * v.z)
    }
    /// Horizontal part.
    pub fn h(self) -> Vect2 {
        Vect2 { x: self.x, y: self.y }
    }
    /// Horizontal norm (ground speed for a velocity).
    pub fn gs(self) -> f64 {
        self.h().norm()
    }
    /// Compass track of a velocity, rad in (−π, π] (atan2(East, North)).
    pub fn trk(self) -> f64 {
        self.x.atan2(self.y)
    }
}

impl std::ops::Sub for Vect3 {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl std::ops::Add for Vect3 {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

/// A horizontal 2-vector (East, North).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vect2 {
    /// East.
    pub x: f64,
    /// North.
    pub y: f64,
}

impl Vect2 {
    /// Dot product.
    pub fn dot(self, o: Self) -> f64 {
        self.x * o.x + self.y * o.y
    }
    /// Determinant `self × o` (2-D cross product).
    pub fn det(self, o: Self) -> f64 {
        self.x * o.y - self.y * o.x
    }
    /// Squared norm.
    pub fn sqv(self) -> f64 {
        self.dot(self)
    }
    /// Norm.
    pub fn norm(self) -> f64 {
        self.sqv().sqrt()
    }
    /// `self + t·v`.
    pub fn linear(self, v: Self, t: f64) -> Self {
        Self { x: self.x + t * v.x, y: self.y + t * v.y }
    }
}
