//! Work shared among scoped threads (std): each worker takes the next piece when it is
//! free, so a slower or busier core takes fewer pieces than a static split would give it.

#![forbid(unsafe_code)]

use std::sync::{Mutex, PoisonError};

/// Runs `f` on every item of `items`, on one thread per worker state of `workers` (this
/// thread runs the last); each call gets its thread's state (e.g. its own workspace).
/// Allocates nothing but the threads.
pub(crate) fn share<I, W>(
    items: I,
    workers: impl Iterator<Item = W>,
    f: impl Fn(&mut W, I::Item) + Sync,
) where
    I: Iterator + Send,
    W: Send,
{
    let queue = Mutex::new(items);
    let (queue, f) = (&queue, &f);
    let work = move |mut w: W| loop {
        // The lock is held only while taking an item.
        let Some(item) = queue.lock().unwrap_or_else(PoisonError::into_inner).next() else {
            break;
        };
        f(&mut w, item);
    };
    std::thread::scope(|scope| {
        let mut workers = workers.peekable();
        while let Some(w) = workers.next() {
            if workers.peek().is_none() {
                work(w);
            } else {
                scope.spawn(move || work(w));
            }
        }
    });
}
