//! Requests are rationed per session: a bucket of `10 x rate` requests, refilled at `rate` a
//! second. A page's bursts (a comparison starting 32 runs, a slider dragged) fit in it; a
//! script looping on the API is told to slow down, and nobody else notices.

use super::session::{Fresh, Session};
use axum::extract::{Request, State};
use axum::http::StatusCode;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Sessions whose buckets are kept before full ones are let go.
const TRACKED: usize = 10_000;

pub struct RateLimit {
    per_second: f64,
    buckets: Mutex<HashMap<String, Bucket>>,
}

struct Bucket {
    tokens: f64,
    filled_at: Instant,
}

impl RateLimit {
    pub fn per_second(per_second: f64) -> Arc<RateLimit> {
        Arc::new(RateLimit {
            per_second,
            buckets: Mutex::new(HashMap::new()),
        })
    }

    fn burst(&self) -> f64 {
        10.0 * self.per_second
    }

    /// Takes one request from `session`'s bucket; false when it is empty.
    fn take(&self, session: &str) -> bool {
        let now = Instant::now();
        let mut buckets = self.buckets.lock().unwrap();
        if buckets.len() > TRACKED {
            let (rate, burst) = (self.per_second, self.burst());
            buckets.retain(|_, b| {
                b.tokens + rate * now.duration_since(b.filled_at).as_secs_f64() < burst
            });
        }
        let bucket = buckets.entry(session.to_string()).or_insert(Bucket {
            tokens: self.burst(),
            filled_at: now,
        });
        let refill = self.per_second * now.duration_since(bucket.filled_at).as_secs_f64();
        bucket.tokens = (bucket.tokens + refill).min(self.burst());
        bucket.filled_at = now;
        if bucket.tokens < 1.0 {
            return false;
        }
        bucket.tokens -= 1.0;
        true
    }
}

/// Whose bucket a request draws on: its session's, or, for a request that came without one
/// (and so would start with a full bucket each time), its address's.
fn ration_of(request: &Request) -> Option<String> {
    let peer = request
        .extensions()
        .get::<axum::extract::ConnectInfo<std::net::SocketAddr>>();
    match (request.extensions().get::<Fresh>(), peer) {
        (Some(Fresh), Some(peer)) => Some(format!("address {}", peer.0.ip())),
        _ => request.extensions().get::<Session>().map(|s| s.0.clone()),
    }
}

/// Refuses a session's API request when its bucket is empty: 429 naming the setting.
pub async fn ration(State(limit): State<Arc<RateLimit>>, request: Request, next: Next) -> Response {
    let api = request.uri().path().starts_with("/api/");
    if api && ration_of(&request).is_some_and(|key| !limit.take(&key)) {
        let error = format!(
            "too many requests from this browser: at most {} a second (the server's --max-requests-per-second); wait a moment",
            limit.per_second
        );
        return (
            StatusCode::TOO_MANY_REQUESTS,
            axum::Json(serde_json::json!({ "error": error })),
        )
            .into_response();
    }
    next.run(request).await
}
