//! The learned maps: one network shape (`mlp`), the 5-60-12
//! forward-kinematics network with its error channel run backwards (and
//! that channel alone, without the output layer it discards), its
//! training, the goal network of goals as inputs, and the network file's
//! text format.

pub(crate) mod channel;
pub mod fk_net;
pub mod fk_train;
pub(crate) mod goal_net;
pub(crate) mod mlp;
pub mod net_file;
