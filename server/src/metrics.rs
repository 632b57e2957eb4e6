//! Prometheus metrics of one server: request counts and latencies, render latency and cache
//! outcomes, capture and edit submissions, queue depth (read at scrape time), and the job durations and
//! iteration rates the in-process worker reports through [`Metrics::observe_job`].

use prometheus::{
    Encoder, Gauge, HistogramOpts, HistogramVec, IntCounterVec, IntGaugeVec, Opts, Registry,
    TextEncoder,
};
use swatch_store::QueueDepth;

/// The media type of the text exposition format.
pub const METRICS_CONTENT_TYPE: &str = "text/plain; version=0.0.4; charset=utf-8";

/// This server's metric families, in their own registry (tests run several servers at once).
#[derive(Clone)]
pub struct Metrics {
    registry: Registry,
    requests: IntCounterVec,
    request_seconds: HistogramVec,
    render_seconds: HistogramVec,
    render_cache: IntCounterVec,
    captures: IntCounterVec,
    edits: IntCounterVec,
    queue_depth: IntGaugeVec,
    job_seconds: HistogramVec,
    iterations_per_second: Gauge,
}

/// Registering fixed, distinct families into a fresh registry cannot fail; should the crate
/// ever refuse one, the family still works, it is just not exported.
fn register<T: prometheus::core::Collector + Clone + 'static>(r: &Registry, c: T) -> T {
    if let Err(e) = r.register(Box::new(c.clone())) {
        tracing::error!(error = %e, "metric not registered");
    }
    c
}

/// Buckets from 5 ms to 10 min, for latencies and job durations.
const SECONDS: &[f64] = &[
    0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0, 600.0,
];

impl Metrics {
    /// Fresh, zeroed families; the main series exist from the start (at zero), so dashboards
    /// and alerts see them before the first job or render.
    pub fn new() -> Result<Self, prometheus::Error> {
        let m = Self::families()?;
        for kind in ["capture", "edit", "render"] {
            for outcome in ["succeeded", "failed"] {
                m.job_seconds.with_label_values(&[kind, outcome]);
            }
        }
        for target in ["map", "render"] {
            m.render_seconds.with_label_values(&[target]);
        }
        for state in ["queued", "running"] {
            m.queue_depth.with_label_values(&[state]);
        }
        Ok(m)
    }

    fn families() -> Result<Self, prometheus::Error> {
        let registry = Registry::new_custom(Some("swatch".into()), None)?;
        let hist = |name: &str, help: &str, labels: &[&str]| {
            HistogramVec::new(
                HistogramOpts::new(name, help).buckets(SECONDS.to_vec()),
                labels,
            )
        };
        Ok(Self {
            requests: register(
                &registry,
                IntCounterVec::new(
                    Opts::new("http_requests_total", "HTTP requests answered"),
                    &["method", "route", "status"],
                )?,
            ),
            request_seconds: register(
                &registry,
                hist(
                    "http_request_duration_seconds",
                    "Time to answer HTTP requests",
                    &["method", "route"],
                )?,
            ),
            render_seconds: register(
                &registry,
                hist(
                    "render_duration_seconds",
                    "Time to synthesise and encode a map or render in the request",
                    &["target"],
                )?,
            ),
            render_cache: register(
                &registry,
                IntCounterVec::new(
                    Opts::new(
                        "render_requests_total",
                        "Map and render requests by outcome",
                    ),
                    &["outcome"],
                )?,
            ),
            captures: register(
                &registry,
                IntCounterVec::new(
                    Opts::new(
                        "capture_submissions_total",
                        "Capture submissions by outcome",
                    ),
                    &["outcome"],
                )?,
            ),
            edits: register(
                &registry,
                IntCounterVec::new(
                    Opts::new(
                        "edit_submissions_total",
                        "Material edit submissions by outcome",
                    ),
                    &["outcome"],
                )?,
            ),
            queue_depth: register(
                &registry,
                IntGaugeVec::new(
                    Opts::new("queue_depth", "Live jobs in the queue by state"),
                    &["state"],
                )?,
            ),
            job_seconds: register(
                &registry,
                hist(
                    "job_duration_seconds",
                    "Time a worker of this process spent on a job",
                    &["kind", "outcome"],
                )?,
            ),
            iterations_per_second: register(
                &registry,
                Gauge::new(
                    "capture_iterations_per_second",
                    "Optimisation iterations per second of the last capture run here",
                )?,
            ),
            registry,
        })
    }

    /// Counts one answered request.
    pub fn observe_request(&self, method: &str, route: &str, status: u16, seconds: f64) {
        self.requests
            .with_label_values(&[method, route, &status.to_string()])
            .inc();
        self.request_seconds
            .with_label_values(&[method, route])
            .observe(seconds);
    }

    /// Records an in-request render of `target` (`map` or `render`).
    pub fn observe_render(&self, target: &str, seconds: f64) {
        self.render_seconds
            .with_label_values(&[target])
            .observe(seconds);
    }

    /// Counts a map request by outcome (`hit`, `miss`, `not_modified`, `queued`).
    pub fn count_render(&self, outcome: &str) {
        self.render_cache.with_label_values(&[outcome]).inc();
    }

    /// Counts a capture submission by outcome (`accepted`, `replayed`, `refused`).
    pub fn count_capture(&self, outcome: &str) {
        self.captures.with_label_values(&[outcome]).inc();
    }

    /// Counts an edit submission by outcome (`accepted`, `replayed`, `refused`).
    pub fn count_edit(&self, outcome: &str) {
        self.edits.with_label_values(&[outcome]).inc();
    }

    /// Records a job finished by a worker of this process, and for captures its iteration rate.
    pub fn observe_job(
        &self,
        kind: &str,
        outcome: &str,
        seconds: f64,
        iterations_per_second: Option<f64>,
    ) {
        self.job_seconds
            .with_label_values(&[kind, outcome])
            .observe(seconds);
        if let Some(rate) = iterations_per_second.filter(|r| r.is_finite()) {
            self.iterations_per_second.set(rate);
        }
    }

    /// The text exposition, with the queue depth as read just now (absent if unreadable).
    pub fn render(&self, depth: Option<QueueDepth>) -> String {
        if let Some(d) = depth {
            let set = |state: &str, n: u64| {
                self.queue_depth
                    .with_label_values(&[state])
                    .set(i64::try_from(n).unwrap_or(i64::MAX));
            };
            set("queued", d.queued);
            set("running", d.running);
        }
        let mut out = Vec::new();
        if let Err(e) = TextEncoder::new().encode(&self.registry.gather(), &mut out) {
            tracing::error!(error = %e, "metrics encoding failed");
        }
        String::from_utf8_lossy(&out).into_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_family_appears_in_the_exposition_once_observed() {
        let m = Metrics::new().unwrap();
        m.observe_request("GET", "/healthz", 200, 0.001);
        m.observe_render("map", 0.2);
        m.count_render("hit");
        m.count_capture("accepted");
        m.observe_job("capture", "succeeded", 3.0, Some(12.5));
        let text = m.render(Some(QueueDepth {
            queued: 3,
            running: 1,
        }));
        for needle in [
            "swatch_http_requests_total{method=\"GET\",route=\"/healthz\",status=\"200\"} 1",
            "swatch_queue_depth{state=\"queued\"} 3",
            "swatch_queue_depth{state=\"running\"} 1",
            "swatch_render_duration_seconds_count{target=\"map\"} 1",
            "swatch_job_duration_seconds_count{kind=\"capture\",outcome=\"succeeded\"} 1",
            "swatch_capture_iterations_per_second 12.5",
        ] {
            assert!(text.contains(needle), "missing {needle} in\n{text}");
        }
    }
}
