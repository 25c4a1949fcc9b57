// `aethc lsp`: a Language Server over stdio. Keeps the open documents (full-text sync),
// checks each on open and change and publishes its diagnostics, and answers hover,
// definition and document symbols. One message at a time, in order; a malformed message,
// an unknown method or a failure while answering gets an error response, never an exit.
#pragma once

#include "driver/lsp/document_analysis.h"
#include "driver/lsp/json_value.h"

#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace aether::driver::lsp {

class Server {
public:
    // `includeDirs` come before the workspace folders and the standard library on the
    // module search path, as `aethc check -I` does.
    Server(std::vector<std::string> includeDirs, std::ostream& log);

    // Serves until `exit` or the end of input; returns the process's exit code (0 after a
    // `shutdown` request, 1 otherwise, as LSP asks).
    int Run(std::istream& in, std::ostream& out);

private:
    struct Document {
        std::string path;
        std::string text;
        std::unique_ptr<DocumentAnalysis> analysis;
    };

    void Handle(const Json& message);
    Json Answer(const std::string& method, const Json& params);
    void Notice(const std::string& method, const Json& params);
    Json Initialize(const Json& params);
    void Open(const std::string& uri, std::string text);
    void Reanalyze();
    const Document& DocumentOf(const Json& params) const;
    void Send(const Json& message);

    std::vector<std::string> includeDirs_;
    std::vector<std::string> workspaceDirs_;
    std::ostream& log_;
    std::ostream* out_ = nullptr;
    std::map<std::string, Document> documents_; // by URI
    PositionEncoding encoding_ = PositionEncoding::Utf16;
    bool initialized_ = false;
    bool shutdown_ = false;
    bool exit_ = false;
};

} // namespace aether::driver::lsp
