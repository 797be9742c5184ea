//! Starting the server: the Rerun hosting, the store (marking runs a crash interrupted), the
//! run manager, the listener, and a graceful stop that finishes every open recording.

use super::{AppState, ServerOptions, api, instructor, rate, rerun_host, router};
use crate::runs::RunManager;
use std::sync::Arc;

async fn shutdown_signal() {
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = terminate => {}
    }
}

pub fn serve(args: ServerOptions) -> Result<(), String> {
    crate::runs::pool::a_heap_per_thread();
    let homework = crate::homework::Homework::load(args.assignment.as_deref())
        .map_err(|e| format!("--assignment: {e}"))?;
    let runtime = tokio::runtime::Runtime::new()
        .map_err(|e| format!("cannot start the async runtime: {e}"))?;
    let rerun = if args.no_rerun {
        None
    } else {
        Some(rerun_host::host_rerun(&args, &runtime)?)
    };
    let target = crate::recording::RecordingTarget {
        directory: crate::recording::recordings_dir(&args.data_dir),
        proxy_url: rerun.as_ref().map(|links| links.proxy.clone()),
    };
    let store = Arc::new(crate::store::Store::open(&args.data_dir).map_err(|e| e.to_string())?);
    let interrupted = store.mark_interrupted().map_err(|e| e.to_string())?;
    if interrupted > 0 {
        eprintln!(
            "{interrupted} run(s) were live when the server last stopped: marked interrupted"
        );
    }
    let recording = crate::runs::Recording {
        target,
        store: Some(store.clone()),
    };
    let state = AppState {
        runs: Arc::new(
            RunManager::new(args.max_concurrent_runs, Some(recording))
                .with_session_cap(args.max_runs_per_session)
                .with_training_cap(std::time::Duration::from_secs(args.max_run_seconds))
                .with_recording_cap(args.max_recording_kb * 1024)
                .forgetting_after(std::time::Duration::from_secs(
                    args.forget_runs_after_seconds,
                )),
        ),
        store,
        rerun,
        rate: rate::RateLimit::per_second(args.max_requests_per_second),
        classroom: Arc::new(instructor::Classroom::with_instructor(crate::random_id())),
        homework: Arc::new(homework),
    };
    let runs = state.runs.clone();
    runtime.block_on(async move {
        let address = format!("{}:{}", args.host, args.port);
        let listener = tokio::net::TcpListener::bind(&address)
            .await
            .map_err(|e| format!("cannot listen on {address}: {e} (try --port)"))?;
        let local = listener.local_addr().map_err(|e| e.to_string())?;
        println!("policylab is serving on http://{local}/");
        if local.ip().is_loopback() {
            println!("Only this machine can reach it; --host 0.0.0.0 opens it to a classroom.");
        } else {
            println!(
                "Open to the network: every machine that can reach this one on port {} may use the labs (each browser gets a private session).",
                local.port()
            );
        }
        if let Some(links) = &state.rerun {
            println!(
                "Rerun: web viewer {} , live proxy {} (this machine only: it shows every session's runs; other machines open their own recordings)",
                links.viewer, links.proxy
            );
        }
        println!("Data: {} (runs, demonstrations, maps and recordings)", args.data_dir.display());
        let assignment = &state.homework.assignment;
        println!(
            "Homework: {} ({} tasks, {} points) at http://{local}/homework",
            assignment.title,
            assignment.tasks.len(),
            assignment.total_points()
        );
        if let Some(token) = state.classroom.token() {
            println!("Instructor (keep this link to yourself): http://{local}/instructor?token={token}");
        }
        let limit = args.max_request_kb * 1024;
        let app = router(state)
            .layer(axum::extract::DefaultBodyLimit::max(limit))
            .layer(axum::middleware::from_fn_with_state(
                limit,
                api::refuse_large_bodies,
            ));
        axum::serve(
            listener,
            app.into_make_service_with_connect_info::<std::net::SocketAddr>(),
        )
            .with_graceful_shutdown(shutdown_signal())
            .await
            .map_err(|e| format!("the server stopped: {e}"))
    })?;
    // Every open recording is finished before the process ends.
    runs.shutdown(std::time::Duration::from_secs(10));
    Ok(())
}
