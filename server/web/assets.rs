//! The files of `static/`, embedded in the binary: validators so that a reload costs a few
//! bytes, immutable caching for the versioned vendored libraries, and gzip for the rest.

use axum::extract::Path;
use axum::http::StatusCode;
use axum::http::header;
use axum::response::{IntoResponse, Response};

#[derive(rust_embed::Embed)]
#[folder = "static/"]
struct Assets;

/// A file of `static/`, with a validator: its content's hash as the ETag, so a reload asks
/// "still this?" and gets 304 with no body. Vendored libraries sit in folders named with their
/// version (`vendor/katex-0.19.1/`), so what such an address serves never changes: browsers keep
/// them without asking again.
pub async fn asset(Path(path): Path<String>, headers: axum::http::HeaderMap) -> Response {
    let Some(file) = Assets::get(&path) else {
        return (StatusCode::NOT_FOUND, format!("no asset '{path}'")).into_response();
    };
    let hash = file.metadata.sha256_hash();
    let etag = format!(
        "\"{}\"",
        hash[..16]
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect::<String>()
    );
    let caching = if path.starts_with("vendor/") {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    };
    let validators = [
        (header::ETAG, etag.clone()),
        (header::CACHE_CONTROL, caching.to_string()),
    ];
    let unchanged = headers
        .get(header::IF_NONE_MATCH)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|asked| asked.split(',').any(|tag| tag.trim() == etag));
    if unchanged {
        return (StatusCode::NOT_MODIFIED, validators).into_response();
    }
    let mime = file.metadata.mimetype().to_string();
    (validators, [(header::CONTENT_TYPE, mime)], file.data).into_response()
}

/// Pages, scripts and JSON gzipped for a classroom's shared network; zips and recordings are
/// compressed already.
pub fn compression()
-> tower_http::compression::CompressionLayer<impl tower_http::compression::Predicate> {
    use tower_http::compression::predicate::{NotForContentType, Predicate};
    let predicate = tower_http::compression::DefaultPredicate::new()
        .and(NotForContentType::const_new("application/zip"))
        .and(NotForContentType::const_new("application/octet-stream"));
    tower_http::compression::CompressionLayer::new().compress_when(predicate)
}

/// The icon browsers ask for at the root, the same as the pages link to.
pub async fn favicon(headers: axum::http::HeaderMap) -> Response {
    asset(Path("favicon.svg".to_string()), headers).await
}
