//! A real gRPC endpoint for the stream tests: rerun's message-proxy service,
//! the protocol its viewer serves, implemented with tonic and rerun's own
//! protobuf definitions and run in-process. (The SDK's own server needs
//! rerun's `server` feature, which the crate does not build.)

use std::net::{SocketAddr, TcpListener};
use std::pin::Pin;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use re_log_encoding::{CachingApplicationIdInjector, ToApplication};
use re_protos::sdk_comms::v1alpha1 as proto;
use re_protos::sdk_comms::v1alpha1::message_proxy_service_server::{
    MessageProxyService, MessageProxyServiceServer,
};
use tonic::codegen::tokio_stream::Stream;
use tonic::transport::server::TcpIncoming;
use tonic::{Request, Response, Status, Streaming};

use pdff::observer::rerun::Readback;

/// A port nothing listens on (for now).
pub fn free_port() -> u16 {
    // Never the same port twice in one test process: the tests run in
    // parallel, and a port one test picked (and released) must not go to
    // another before the first starts its server on it.
    static TAKEN: std::sync::Mutex<Vec<u16>> = std::sync::Mutex::new(Vec::new());
    loop {
        let port = TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let mut taken = TAKEN.lock().unwrap_or_else(|p| p.into_inner());
        if !taken.contains(&port) {
            taken.push(port);
            return port;
        }
    }
}

/// The URL of a viewer on `port` of this machine.
pub fn url(port: u16) -> String {
    format!("rerun+http://127.0.0.1:{port}/proxy")
}

#[derive(Default)]
struct Proxy {
    received: Arc<Mutex<Vec<rerun::log::LogMsg>>>,
}

type Empty<T> = Pin<Box<dyn Stream<Item = Result<T, Status>> + Send>>;

#[tonic::async_trait]
impl MessageProxyService for Proxy {
    async fn write_messages(
        &self,
        request: Request<Streaming<proto::WriteMessagesRequest>>,
    ) -> Result<Response<proto::WriteMessagesResponse>, Status> {
        let mut stream = request.into_inner();
        let mut injector = CachingApplicationIdInjector::default();
        while let Some(message) = stream.message().await? {
            let Some(log_msg) = message.log_msg else { continue };
            let decoded = log_msg
                .to_application((&mut injector, None))
                .map_err(|e| Status::invalid_argument(e.to_string()))?;
            self.received.lock().unwrap().push(decoded);
        }
        Ok(Response::new(proto::WriteMessagesResponse {}))
    }

    type ReadMessagesStream = Empty<proto::ReadMessagesResponse>;

    async fn read_messages(
        &self,
        _: Request<proto::ReadMessagesRequest>,
    ) -> Result<Response<Self::ReadMessagesStream>, Status> {
        Err(Status::unimplemented("a test server only receives"))
    }

    async fn write_table(
        &self,
        _: Request<proto::WriteTableRequest>,
    ) -> Result<Response<proto::WriteTableResponse>, Status> {
        Err(Status::unimplemented("a test server only receives"))
    }

    type ReadTablesStream = Empty<proto::ReadTablesResponse>;

    async fn read_tables(
        &self,
        _: Request<proto::ReadTablesRequest>,
    ) -> Result<Response<Self::ReadTablesStream>, Status> {
        Err(Status::unimplemented("a test server only receives"))
    }
}

/// A viewer stand-in listening on a port of this machine; it keeps every
/// message it receives. Stops when dropped.
pub struct Server {
    runtime: Option<tokio::runtime::Runtime>,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    received: Arc<Mutex<Vec<rerun::log::LogMsg>>>,
}

impl Server {
    /// Starts serving on `port`; returns once it accepts connections: the
    /// port is bound and listening before this returns (connections queue
    /// until the server's task takes them), so nobody has to wait for it.
    pub fn start(port: u16) -> Server {
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(1)
            .enable_all()
            .build()
            .unwrap();
        let proxy = Proxy::default();
        let received = proxy.received.clone();
        let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
        let addr = SocketAddr::from(([127, 0, 0, 1], port));
        // Bound here, in the runtime's context, as serve_with_shutdown
        // would bind it (with its default TCP_NODELAY).
        let incoming = {
            let _context = runtime.enter();
            TcpIncoming::bind(addr)
                .unwrap_or_else(|e| panic!("the test server cannot listen on {addr}: {e}"))
                .with_nodelay(Some(true))
        };
        runtime.spawn(async move {
            tonic::transport::Server::builder()
                .serve_with_incoming_shutdown(MessageProxyServiceServer::new(proxy), incoming, async {
                    let _ = stopped.await;
                })
                .await
                .unwrap();
        });
        Server {
            runtime: Some(runtime),
            stop: Some(stop),
            received,
        }
    }

    /// Every message received so far.
    pub fn messages(&self) -> Vec<rerun::log::LogMsg> {
        self.received.lock().unwrap().clone()
    }

    /// Waits (at most `timeout`) until `done` holds for what was received;
    /// decodes again only when more messages have come.
    pub fn wait_for(&self, timeout: Duration, done: impl Fn(&Readback) -> bool) -> Readback {
        let start = Instant::now();
        let mut decoded = None;
        let mut r = Readback::default();
        loop {
            if decoded != Some(self.received.lock().unwrap().len()) {
                let messages = self.messages();
                decoded = Some(messages.len());
                r = Readback::from_messages(&messages).unwrap();
            }
            if done(&r) || start.elapsed() > timeout {
                return r;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(runtime) = self.runtime.take() {
            runtime.shutdown_timeout(Duration::from_secs(2));
        }
    }
}
