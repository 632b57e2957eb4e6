//! What every handler shares: the store, object storage, metrics, limits, the gate that bounds
//! CPU-heavy work, and the shutdown signal that ends event streams.

use std::collections::HashMap;
use std::ops::Deref;
use std::sync::{Arc, Mutex};

use swatch_core::image_io::PhotoLimits;
use swatch_store::{ObjectStorage, Store};
use tokio::sync::{OwnedMutexGuard, Semaphore};
use tokio_util::sync::CancellationToken;

use crate::config::Limits;
use crate::metrics::Metrics;
use crate::signing::Signer;

/// Shared state of one server; cheap to clone.
#[derive(Clone)]
pub struct AppState(Arc<Inner>);

/// The fields of [`AppState`].
pub struct Inner {
    /// The database.
    pub store: Store,
    /// Photos, pattern images, cached renders.
    pub objects: ObjectStorage,
    /// This server's metrics.
    pub metrics: Metrics,
    /// API bounds.
    pub limits: Limits,
    /// Bounds on uploaded photos (checked before anything is queued).
    pub photo_limits: PhotoLimits,
    /// Permits for CPU-heavy work (renders, photo decodes): they use every core through rayon,
    /// so running more at once only adds memory.
    pub cpu: Arc<Semaphore>,
    /// One in-request render per (material, variant) at a time; later requests wait and then
    /// find the cached result.
    pub render_locks: KeyedLocks,
    /// Signs and checks the URLs that work without a key.
    pub signer: Signer,
    /// Cancelled when the server shuts down.
    pub shutdown: CancellationToken,
}

impl AppState {
    /// Bundles the parts.
    pub fn new(
        store: Store,
        objects: ObjectStorage,
        metrics: Metrics,
        limits: Limits,
        signer: Signer,
        shutdown: CancellationToken,
    ) -> Self {
        let photo_limits = PhotoLimits {
            max_bytes: limits.max_upload_bytes,
            ..PhotoLimits::default()
        };
        let cpu = Arc::new(Semaphore::new(limits.cpu_concurrency.max(1)));
        Self(Arc::new(Inner {
            store,
            objects,
            metrics,
            limits,
            photo_limits,
            cpu,
            render_locks: KeyedLocks::default(),
            signer,
            shutdown,
        }))
    }
}

impl Deref for AppState {
    type Target = Inner;
    fn deref(&self) -> &Inner {
        &self.0
    }
}

type LockMap = Mutex<HashMap<String, Arc<tokio::sync::Mutex<()>>>>;

/// Async mutexes by key, created on demand and dropped when nobody holds or waits for them.
/// Cheap to clone (clones share the locks).
#[derive(Default, Clone)]
pub struct KeyedLocks {
    locks: Arc<LockMap>,
}

/// Holds one key's lock (movable into a task); releasing it forgets the key when nobody else
/// wants it.
pub struct KeyedGuard {
    owner: Arc<LockMap>,
    key: String,
    guard: Option<OwnedMutexGuard<()>>,
}

impl KeyedLocks {
    /// Waits for `key`'s lock.
    pub async fn lock(&self, key: &str) -> KeyedGuard {
        let lock = {
            let mut map = self.locks.lock().unwrap_or_else(|p| p.into_inner());
            map.entry(key.to_owned()).or_default().clone()
        };
        let guard = lock.lock_owned().await;
        KeyedGuard {
            owner: self.locks.clone(),
            key: key.to_owned(),
            guard: Some(guard),
        }
    }

    /// Keys currently held or awaited.
    pub fn len(&self) -> usize {
        self.locks.lock().unwrap_or_else(|p| p.into_inner()).len()
    }

    /// True when no key is held or awaited.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Drop for KeyedGuard {
    fn drop(&mut self) {
        self.guard.take();
        let mut map = self.owner.lock().unwrap_or_else(|p| p.into_inner());
        // Only the map holds it now: no holder, no waiter (waiters hold a clone).
        if map
            .get(&self.key)
            .is_some_and(|l| Arc::strong_count(l) == 1)
        {
            map.remove(&self.key);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[tokio::test]
    async fn a_key_is_held_by_one_task_at_a_time_and_forgotten_after() {
        let locks = KeyedLocks::default();
        let g = locks.lock("a").await;
        let other = {
            let locks = locks.clone();
            tokio::spawn(async move {
                let _g = locks.lock("a").await;
            })
        };
        tokio::time::sleep(Duration::from_millis(20)).await;
        assert!(!other.is_finished(), "the second locker must wait");
        let _b = locks.lock("b").await; // other keys are independent
        drop(g);
        other.await.unwrap();
        drop(_b);
        assert!(locks.is_empty());
    }
}
