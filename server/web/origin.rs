//! Only pages this server served may change its state: a request that changes something (any
//! method but GET, HEAD and OPTIONS) or opens a WebSocket, and that comes from a browser page
//! (it carries an Origin), must come from this server's own origin. Another site open in the
//! same browser then cannot start, steer, stop or delete anything. Tools that send no Origin
//! (the command line, curl, scripts) are not browsers' pages and pass.

use axum::Json;
use axum::extract::Request;
use axum::http::{HeaderMap, Method, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

/// Whether `origin` ("http://host:port") names the host this request was sent to.
fn same_origin(origin: &str, headers: &HeaderMap) -> bool {
    let host = headers.get(header::HOST).and_then(|h| h.to_str().ok());
    let origin_host = origin
        .strip_prefix("http://")
        .or_else(|| origin.strip_prefix("https://"));
    matches!((origin_host, host), (Some(o), Some(h)) if o.eq_ignore_ascii_case(h))
}

pub async fn same_origin_only(request: Request, next: Next) -> Response {
    let changes_state = !matches!(
        *request.method(),
        Method::GET | Method::HEAD | Method::OPTIONS
    );
    let opens_socket = request.headers().contains_key(header::UPGRADE);
    if changes_state || opens_socket {
        let origin = request
            .headers()
            .get(header::ORIGIN)
            .map(|o| o.to_str().unwrap_or("?"));
        if let Some(origin) = origin
            && !same_origin(origin, request.headers())
        {
            let error = format!(
                "refused: this request comes from a page at {origin}; only this server's own pages may change it"
            );
            return (
                StatusCode::FORBIDDEN,
                Json(serde_json::json!({ "error": error })),
            )
                .into_response();
        }
    }
    next.run(request).await
}
