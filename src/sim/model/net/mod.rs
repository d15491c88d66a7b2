//! Net.
pub mod fk_net;
pub mod fk_train;
pub mod goal_net;
pub mod mlp;
pub mod net_file;
