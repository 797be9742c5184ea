//! The Rerun gRPC proxy and web viewer that this server hosts, and where a page finds them.

use super::{AppState, ServerOptions};
use axum::extract::State;

/// Where the Rerun proxy and web viewer of this server are, for the pages' links.
#[derive(Debug, Clone, serde::Serialize)]
pub struct RerunLinks {
    pub proxy: String,
    pub viewer: String,
}

/// Hosts the gRPC proxy (with a memory limit) on the runtime and the web viewer on its own
/// port; both live as long as the process. Port 0 is any free port: each is bound here, before
/// anything is served, and the links name the ports bound.
pub fn host_rerun(
    args: &ServerOptions,
    runtime: &tokio::runtime::Runtime,
) -> Result<RerunLinks, String> {
    // The proxy shows every session's runs to whoever connects, so it listens on this machine
    // only, whatever --host says.
    let address = std::net::SocketAddr::from(([127, 0, 0, 1], args.rerun_port));
    let listener = runtime
        .block_on(tokio::net::TcpListener::bind(address))
        .and_then(|listener| Ok((listener.local_addr()?, listener)))
        .map_err(|e| {
            format!(
                "cannot host the Rerun proxy on {address}: {e} (try --rerun-port or --no-rerun)"
            )
        });
    let (address, listener) = listener?;
    let options = re_sdk::ServerOptions {
        memory_limit: re_sdk::MemoryLimit::from_bytes(args.rerun_memory_mb * 1024 * 1024),
        ..Default::default()
    };
    runtime.spawn(async move {
        if let Err(error) = serve_proxy(listener, options).await {
            eprintln!("the Rerun proxy stopped: {error}");
        }
    });
    let proxy = format!("rerun+http://{address}/proxy");
    let viewer = re_sdk::web_viewer::WebViewerConfig {
        bind_ip: args.host.clone(),
        web_port: args.viewer_port.into(),
        connect_to: vec![proxy.clone()],
        open_browser: false,
        ..Default::default()
    }
    .host_web_viewer()
    .map_err(|e| {
        format!(
            "cannot host the Rerun web viewer on port {}: {e} (try --viewer-port or --no-rerun)",
            args.viewer_port
        )
    })?;
    let links = RerunLinks {
        proxy,
        viewer: viewer.server_url(),
    };
    // The viewer server stops when dropped; it serves until the process ends.
    std::mem::forget(viewer);
    Ok(links)
}

/// Rerun's message proxy, as `re_grpc_server::serve` sets it up (gRPC and gRPC-web, CORS,
/// keep-alive pings), but on a listener already bound, which `serve` cannot take.
async fn serve_proxy(
    listener: tokio::net::TcpListener,
    options: re_sdk::ServerOptions,
) -> Result<(), tonic::transport::Error> {
    use re_protos::sdk_comms::v1alpha1::message_proxy_service_server::MessageProxyServiceServer;
    use re_sdk::external::re_grpc_server::{
        self, MAX_DECODING_MESSAGE_SIZE, MAX_ENCODING_MESSAGE_SIZE, MessageProxy,
    };
    let cors = re_grpc_server::cors_layer(&options.cors_allowed_origins);
    let proxy = MessageProxyServiceServer::new(MessageProxy::new(options))
        .max_decoding_message_size(MAX_DECODING_MESSAGE_SIZE)
        .max_encoding_message_size(MAX_ENCODING_MESSAGE_SIZE);
    let incoming = tonic::transport::server::TcpIncoming::from(listener).with_nodelay(Some(true));
    tonic::transport::Server::builder()
        .accept_http1(true)
        .http2_keepalive_interval(Some(std::time::Duration::from_secs(10)))
        .http2_keepalive_timeout(Some(std::time::Duration::from_secs(20)))
        .layer(cors)
        .layer(tonic_web::GrpcWebLayer::new())
        .add_service(proxy)
        .serve_with_incoming(incoming)
        .await
}

/// Where the Rerun web viewer and proxy are (null with `--no-rerun`), and whether this browser
/// can watch the live proxy: only on the server's own machine, since the proxy shows every
/// session's runs to whoever connects. Elsewhere the viewer opens a run's recording file, which
/// its key keeps private.
pub async fn rerun_links(
    State(state): State<AppState>,
    request: axum::extract::Request,
) -> axum::Json<serde_json::Value> {
    let Some(links) = &state.rerun else {
        return axum::Json(serde_json::Value::Null);
    };
    let peer = request
        .extensions()
        .get::<axum::extract::ConnectInfo<std::net::SocketAddr>>();
    let live = peer.is_some_and(|peer| peer.0.ip().is_loopback());
    axum::Json(serde_json::json!({ "proxy": links.proxy, "viewer": links.viewer, "live": live }))
}
