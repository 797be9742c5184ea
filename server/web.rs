//! The web server: axum on tokio, pages rendered with askama.

use crate::cli::ServeArgs;
use askama::Template;
use axum::Router;
use axum::http::StatusCode;
use axum::response::{Html, IntoResponse, Response};
use axum::routing::get;

#[derive(Template)]
#[template(path = "index.html")]
struct HomePage {
    version: &'static str,
}

async fn home() -> Response {
    render(HomePage {
        version: env!("CARGO_PKG_VERSION"),
    })
}

fn render(page: impl Template) -> Response {
    match page.render() {
        Ok(html) => Html(html).into_response(),
        Err(error) => (
            StatusCode::INTERNAL_SERVER_ERROR,
            format!("page failed to render: {error}"),
        )
            .into_response(),
    }
}

pub fn router() -> Router {
    Router::new().route("/", get(home))
}

pub fn serve(args: ServeArgs) -> Result<(), String> {
    let runtime = tokio::runtime::Runtime::new()
        .map_err(|e| format!("cannot start the async runtime: {e}"))?;
    runtime.block_on(async move {
        let address = format!("{}:{}", args.host, args.port);
        let listener = tokio::net::TcpListener::bind(&address)
            .await
            .map_err(|e| format!("cannot listen on {address}: {e} (try --port)"))?;
        let local = listener.local_addr().map_err(|e| e.to_string())?;
        println!("policylab is serving on http://{local}/");
        axum::serve(listener, router())
            .with_graceful_shutdown(async {
                let _ = tokio::signal::ctrl_c().await;
            })
            .await
            .map_err(|e| format!("the server stopped: {e}"))
    })
}
