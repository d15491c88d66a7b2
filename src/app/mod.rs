//! The explorer's brain, with no terminal: the key table (`bindings`), what
//! the UI holds (`state`) and is sent (`view`), the words between the two
//! threads (`protocol`), the thread that owns the simulation (`worker`,
//! `link`, `pace`) and the scenes it runs (`scene`), with the whole-run
//! timeline (`timeline`); and how the panes that show the plane frame it:
//! what matters in each (`focus`), the box kept from frame to frame and the
//! zoom (`framing`), the one mapping from the plane to cells (`viewport`).
//!
//! The crate exports what drives the explorer without a terminal (tests,
//! benches): the app state, the protocol, the views and the worker.
pub(crate) mod bindings;
pub(crate) mod chart;
pub(crate) mod events;
pub(crate) mod focus;
pub(crate) mod framing;
pub(crate) mod keys;
pub(crate) mod link;
pub(crate) mod live_view;
pub(crate) mod pace;
pub(crate) mod panel;
pub(crate) mod prompt;
pub(crate) mod protocol;
pub(crate) mod scene;
pub(crate) mod state;
pub(crate) mod tally;
pub(crate) mod timeline;
pub(crate) mod trail;
pub(crate) mod view;
pub(crate) mod viewport;
pub(crate) mod worker;

pub use chart::{ChartMode, ChartView};
pub use events::{Ending, Iteration, Learner, Push};
pub use framing::{Frames, Framing, Lens, Pane};
pub use link::Link;
pub use live_view::{ParamView, TimelineView};
pub use pace::{DEFAULT_SPEED, Speed};
pub use panel::Panel;
pub use prompt::Prompt;
pub use protocol::{ArrowEnd, Command, Notice, Screen, Tone, Update};
pub use scene::reach::ReachScene;
pub use state::{App, MESSAGE_TIME, Message, Pointer, Spot};
pub use tally::Tally;
pub use timeline::Seek;
pub use timeline::Timeline;
pub use trail::{TRAIL, Trail};
pub use view::{AlvisView, ReachView, SceneView, UnitView, View};
pub use view::{Mode, SceneKind};
pub use viewport::{Bounds, Cells, Viewport};
pub use worker::{Options, Worker};
