//! The body: Figure 1's planar five-joint trunk (joints 4°..176°, points a..f,
//! f the anchor), its exact kinematics and Jacobian, and which body the
//! joints make (the trunk or the two-handed pincer).

pub(crate) mod kind;
pub mod robot;
