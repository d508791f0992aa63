//! Numbers in messages, in shortest round-trip form: the beam crate's [`Num`] and [`Nums`],
//! which every crate of the workspace prints its messages' numbers with.

pub use beam::num::{Num, Nums};
