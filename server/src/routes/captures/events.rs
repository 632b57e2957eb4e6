//! `GET /v1/captures/{id}/events`: server-sent events. A `progress` event (the capture as JSON)
//! whenever it changes, then one `done` event in its terminal state, and the stream ends. The
//! store is polled; the stream also ends, without `done`, when the server shuts down.

use std::convert::Infallible;
use std::time::Duration;

use axum::extract::{Path, State};
use axum::response::sse::{Event, KeepAlive, Sse};
use chrono::{DateTime, Utc};
use futures_util::Stream;
use swatch_store::{Job, JobId, JobState, TenantId};

use super::{CaptureView, find, get::ShowCaptureError};
use crate::auth::Tenant;
use crate::problem::Problem;
use crate::state::AppState;

/// Comments sent while nothing changes, so proxies keep the connection.
const KEEP_ALIVE: Duration = Duration::from_secs(15);

/// What identifies a change worth an event: state, iteration, last heartbeat, last update.
type Seen = (JobState, u32, Option<DateTime<Utc>>, DateTime<Utc>);

/// What the poller remembers between events.
struct Poller {
    state: AppState,
    tenant: TenantId,
    id: JobId,
    first: Option<Job>,
    last: Option<Seen>,
    done: bool,
}

/// The SSE event of a view: `done` once terminal, else `progress`.
fn event_of(view: &CaptureView) -> Event {
    let name = if view.state.is_terminal() {
        "done"
    } else {
        "progress"
    };
    Event::default()
        .event(name)
        .json_data(view)
        .unwrap_or_else(|_| Event::default().event(name).data("{}"))
}

/// The next event, or `None` to end the stream.
async fn next(mut p: Poller) -> Option<(Result<Event, Infallible>, Poller)> {
    if p.done {
        return None;
    }
    loop {
        let job = match p.first.take() {
            Some(job) => Ok(job),
            None => {
                tokio::select! {
                    _ = p.state.shutdown.cancelled() => return None,
                    _ = tokio::time::sleep(p.state.limits.events_poll) => {}
                }
                p.state.store.get(p.id, p.tenant).await
            }
        };
        let job = match job {
            Ok(job) => job,
            Err(e) => {
                // Tell the client why the stream ends rather than dropping it silently.
                p.done = true;
                let body = Problem::store(&e).body();
                let event = Event::default()
                    .event("error")
                    .json_data(&body)
                    .unwrap_or_else(|_| Event::default().event("error").data("{}"));
                return Some((Ok(event), p));
            }
        };
        let key = (
            job.state,
            job.progress.map_or(0, |pr| pr.iteration),
            job.heartbeat_at,
            job.updated_at,
        );
        if p.last == Some(key) {
            continue;
        }
        p.last = Some(key);
        let view = CaptureView::of(&job, &p.state.signer);
        p.done = view.state.is_terminal();
        return Some((Ok(event_of(&view)), p));
    }
}

/// Streams the capture's progress until it ends.
#[tracing::instrument(name = "capture_events", skip_all, fields(tenant = %tenant.0, capture = %id))]
pub async fn stream(
    State(state): State<AppState>,
    tenant: Tenant,
    Path(id): Path<String>,
) -> Result<Sse<impl Stream<Item = Result<Event, Infallible>>>, ShowCaptureError> {
    let job = find(&state.store, tenant.0, &id)
        .await
        .map_err(|e| ShowCaptureError::from_store(e, &id))?;
    let poller = Poller {
        state,
        tenant: tenant.0,
        id: job.id,
        first: Some(job),
        last: None,
        done: false,
    };
    Ok(Sse::new(futures_util::stream::unfold(poller, next))
        .keep_alive(KeepAlive::new().interval(KEEP_ALIVE)))
}
