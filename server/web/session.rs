//! Anonymous sessions. Every browser gets one: an HttpOnly, SameSite=Lax cookie holding a random
//! 128-bit id. What a session starts is private to it; another session asking for it is told it
//! does not exist. The id is the only credential, so it is as hard to guess as a run id, and the
//! server keeps no list of them: any well-formed id names a session, and a browser without one
//! (or with a malformed one) is given a new one with the response.

use crate::random_id;
use axum::extract::Request;
use axum::http::header;
use axum::middleware::Next;
use axum::response::Response;

pub const COOKIE: &str = "policylab_session";

/// Kept about half a year: a semester's homework.
const MAX_AGE_DAYS: i64 = 180;

/// The session a request belongs to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Session(pub String);

/// Marks a request that came without a session: its session is new with this response.
#[derive(Debug, Clone, Copy)]
pub struct Fresh;

fn well_formed(id: &str) -> bool {
    id.len() == 32
        && id
            .bytes()
            .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
}

/// The session id the request's cookies carry, if well formed.
fn presented(request: &Request) -> Option<String> {
    request
        .headers()
        .get_all(header::COOKIE)
        .iter()
        .filter_map(|value| value.to_str().ok())
        .flat_map(cookie::Cookie::split_parse)
        .filter_map(Result::ok)
        .find(|c| c.name() == COOKIE && well_formed(c.value()))
        .map(|c| c.value().to_string())
}

/// Puts the request's `Session` in its extensions, and sets the cookie of a new one.
pub async fn attach(mut request: Request, next: Next) -> Response {
    let (id, issued) = match presented(&request) {
        Some(id) => (id, false),
        None => (random_id(), true),
    };
    request.extensions_mut().insert(Session(id.clone()));
    if issued {
        request.extensions_mut().insert(Fresh);
    }
    let mut response = next.run(request).await;
    if issued {
        let cookie = cookie::Cookie::build((COOKIE, id))
            .http_only(true)
            .same_site(cookie::SameSite::Lax)
            .path("/")
            .max_age(cookie::time::Duration::days(MAX_AGE_DAYS))
            .build();
        if let Ok(value) = cookie.to_string().parse() {
            response.headers_mut().append(header::SET_COOKIE, value);
        }
    }
    response
}
