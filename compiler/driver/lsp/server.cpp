#include "driver/lsp/server.h"

#include "driver/lsp/json_rpc.h"
#include "driver/lsp/uri.h"
#include "driver/module_search_path.h"

#include <aether/version.h>

#include <filesystem>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace aether::driver::lsp {

namespace {

// A request whose parameters do not say what LSP says they must.
struct InvalidParams : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct MethodNotFound : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string Canonical(const std::string& path) {
    std::error_code ec;
    return std::filesystem::weakly_canonical(path, ec).string();
}

} // namespace

Server::Server(std::vector<std::string> includeDirs, std::ostream& log)
    : includeDirs_(std::move(includeDirs)), log_(log) {}

int Server::Run(std::istream& in, std::ostream& out) {
    out_ = &out;
    while (!exit_) {
        IncomingMessage m = ReadMessage(in);
        if (m.status == IncomingMessage::Status::End) {
            break;
        }
        if (m.status == IncomingMessage::Status::Malformed) {
            log_ << "aethc lsp: " << m.reason << "\n";
            Send(ErrorResponse(nullptr, ErrorCode::ParseError, m.reason));
            continue;
        }
        Handle(m.body);
    }
    return shutdown_ ? 0 : 1;
}

void Server::Send(const Json& message) {
    WriteMessage(message, *out_);
}

void Server::Handle(const Json& message) {
    if (!message.is_object() || !message.contains("method") || !message["method"].is_string()) {
        // A response to a request of ours (the server sends none) or something else.
        if (message.is_object() && message.contains("id") && !message.contains("result")
            && !message.contains("error")) {
            Send(ErrorResponse(message["id"], ErrorCode::InvalidRequest,
                               "a request needs a string 'method'"));
        } else if (!message.is_object()) {
            Send(ErrorResponse(nullptr, ErrorCode::InvalidRequest,
                               "a message must be a JSON object"));
        }
        return;
    }
    const std::string method = message["method"];
    const Json params = message.value("params", Json::object());
    const bool isRequest = message.contains("id");
    const Json id = isRequest ? message["id"] : Json();
    if (isRequest && !id.is_string() && !id.is_number_integer()) {
        Send(ErrorResponse(nullptr, ErrorCode::InvalidRequest,
                           "a request id must be a number or a string"));
        return;
    }
    if (!isRequest) {
        try {
            Notice(method, params);
        } catch (const std::exception& e) {
            log_ << "aethc lsp: " << method << ": " << e.what() << "\n";
        }
        return;
    }
    if (!initialized_ && method != "initialize") {
        Send(ErrorResponse(id, ErrorCode::ServerNotInitialized,
                           "the server is not initialized yet"));
        return;
    }
    if (shutdown_) {
        Send(ErrorResponse(id, ErrorCode::InvalidRequest, "the server is shutting down"));
        return;
    }
    try {
        Json result = Answer(method, params);
        Send({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
    } catch (const InvalidParams& e) {
        Send(ErrorResponse(id, ErrorCode::InvalidParams, e.what()));
    } catch (const Json::exception& e) {
        Send(ErrorResponse(id, ErrorCode::InvalidParams, method + ": " + e.what()));
    } catch (const MethodNotFound& e) {
        Send(ErrorResponse(id, ErrorCode::MethodNotFound, e.what()));
    } catch (const std::exception& e) {
        log_ << "aethc lsp: internal error in " << method << ": " << e.what() << "\n";
        Send(ErrorResponse(id, ErrorCode::InternalError,
                           "internal error in aethc (please report it): " + std::string(e.what())));
    }
}

Json Server::Initialize(const Json& params) {
    if (initialized_) {
        throw InvalidParams("initialize was already received");
    }
    initialized_ = true;
    // UTF-8 positions when the client offers them: no conversion, and they are what aethc's
    // own diagnostics count.
    const Json::json_pointer offeredAt("/capabilities/general/positionEncodings");
    const Json offered = params.contains(offeredAt) ? params[offeredAt] : Json::array();
    std::string encoding = "utf-16";
    for (const Json& e : offered.is_array() ? offered : Json::array()) {
        if (e == "utf-8") {
            encoding = "utf-8";
            encoding_ = PositionEncoding::Utf8;
        }
    }
    if (params.contains("workspaceFolders") && params["workspaceFolders"].is_array()) {
        for (const Json& folder : params["workspaceFolders"]) {
            if (auto path = PathFromUri(folder.value("uri", ""))) {
                workspaceDirs_.push_back(*path);
            }
        }
    } else if (params.contains("rootUri") && params["rootUri"].is_string()) {
        if (auto path = PathFromUri(params["rootUri"])) {
            workspaceDirs_.push_back(*path);
        }
    }
    if (params.contains("initializationOptions") && params["initializationOptions"].is_object()) {
        // Relative to the (first) workspace folder, as a project's settings would say them.
        const std::filesystem::path base = workspaceDirs_.empty()
                                               ? std::filesystem::path()
                                               : std::filesystem::path(workspaceDirs_.front());
        for (const Json& dir :
             params["initializationOptions"].value("includeDirs", Json::array())) {
            includeDirs_.push_back((base / dir.get<std::string>()).string());
        }
    }
    return {{"capabilities",
             {{"positionEncoding", encoding},
              {"textDocumentSync", {{"openClose", true}, {"change", 1}}},
              {"hoverProvider", true},
              {"definitionProvider", true},
              {"documentSymbolProvider", true}}},
            {"serverInfo", {{"name", "aethc"}, {"version", AETHER_VERSION_STRING}}}};
}

const Server::Document& Server::DocumentOf(const Json& params) const {
    const std::string uri = params.at("textDocument").at("uri").get<std::string>();
    const auto it = documents_.find(uri);
    if (it == documents_.end()) {
        throw InvalidParams("'" + uri + "' is not an open document");
    }
    return it->second;
}

Json Server::Answer(const std::string& method, const Json& params) {
    if (method == "initialize") {
        return Initialize(params);
    }
    if (method == "shutdown") {
        shutdown_ = true;
        return nullptr;
    }
    if (method == "textDocument/hover" || method == "textDocument/definition") {
        const DocumentAnalysis& a = *DocumentOf(params).analysis;
        if (!a.File()) {
            return nullptr;
        }
        const Json& at = params.at("position");
        const uint32_t offset =
            OffsetOf(*a.File(), {at.at("line").get<int64_t>(), at.at("character").get<int64_t>()},
                     encoding_);
        return method == "textDocument/hover" ? a.Hover(offset) : a.Definition(offset);
    }
    if (method == "textDocument/documentSymbol") {
        return DocumentOf(params).analysis->Symbols();
    }
    throw MethodNotFound("unknown method '" + method + "'");
}

void Server::Notice(const std::string& method, const Json& params) {
    if (method == "exit") {
        exit_ = true;
        return;
    }
    if (!initialized_ || shutdown_) {
        return; // LSP: notifications before initialize are dropped
    }
    if (method == "textDocument/didOpen") {
        const Json& doc = params.at("textDocument");
        Open(doc.at("uri").get<std::string>(), doc.at("text").get<std::string>());
    } else if (method == "textDocument/didChange") {
        const std::string uri = params.at("textDocument").at("uri").get<std::string>();
        const Json& changes = params.at("contentChanges");
        if (!documents_.count(uri) || !changes.is_array() || changes.empty()) {
            return;
        }
        // Full synchronization: the last change holds the whole text.
        Open(uri, changes.back().at("text").get<std::string>());
    } else if (method == "textDocument/didClose") {
        const std::string uri = params.at("textDocument").at("uri").get<std::string>();
        if (documents_.erase(uri) > 0) {
            Send({{"jsonrpc", "2.0"},
                  {"method", "textDocument/publishDiagnostics"},
                  {"params", {{"uri", uri}, {"diagnostics", Json::array()}}}});
            Reanalyze();
        }
    }
    // Everything else ($/cancelRequest, initialized, configuration changes) needs nothing.
}

void Server::Open(const std::string& uri, std::string text) {
    const std::optional<std::string> path = PathFromUri(uri);
    if (!path) {
        throw InvalidParams("only file: documents can be checked, not '" + uri + "'");
    }
    documents_[uri] = Document{*path, std::move(text), nullptr};
    Reanalyze();
}

// Every open document again: one may import another whose text just changed.
void Server::Reanalyze() {
    AnalysisOptions options;
    std::vector<std::string> dirs = includeDirs_;
    dirs.insert(dirs.end(), workspaceDirs_.begin(), workspaceDirs_.end());
    options.searchPath = ModuleSearchPath(dirs);
    options.encoding = encoding_;
    for (const auto& [uri, doc] : documents_) {
        options.overlays[Canonical(doc.path)] = doc.text;
    }
    for (auto& [uri, doc] : documents_) {
        doc.analysis = std::make_unique<DocumentAnalysis>(doc.path, options);
        Send({{"jsonrpc", "2.0"},
              {"method", "textDocument/publishDiagnostics"},
              {"params", {{"uri", uri}, {"diagnostics", doc.analysis->Diagnostics()}}}});
    }
}

} // namespace aether::driver::lsp
