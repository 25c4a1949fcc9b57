"""A language-server session for the tests: `aethc lsp` started as a process and driven by
pygls's client over stdio, as an editor would drive it."""

import asyncio
import contextlib
import os
import pathlib
import sys

from lsprotocol import types as lsp
from pygls.lsp.client import LanguageClient

# Generous: the first check of a document loads and checks the standard library it imports.
TIMEOUT_S = 60


class Session:
    def __init__(self, aethc, workspace):
        self.aethc = aethc
        self.workspace = pathlib.Path(workspace)
        self.client = LanguageClient("aether-lsp-tests", "1")
        self.diagnostics = {}
        self._arrived = {}
        self.capabilities = None

        @self.client.feature(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        def _published(params):
            self.diagnostics[params.uri] = list(params.diagnostics)
            self._event(params.uri).set()

    def _event(self, uri):
        return self._arrived.setdefault(uri, asyncio.Event())

    async def __aenter__(self):
        await self.client.start_io(self.aethc, "lsp")
        result = await asyncio.wait_for(
            self.client.initialize_async(
                lsp.InitializeParams(
                    capabilities=lsp.ClientCapabilities(),
                    root_uri=self.workspace.as_uri(),
                    workspace_folders=[
                        lsp.WorkspaceFolder(uri=self.workspace.as_uri(), name="tests")
                    ],
                )
            ),
            TIMEOUT_S,
        )
        self.capabilities = result.capabilities
        self.client.initialized(lsp.InitializedParams())
        return self

    async def __aexit__(self, *exc):
        await asyncio.wait_for(self.client.shutdown_async(None), TIMEOUT_S)
        self.client.exit(None)
        code = await asyncio.wait_for(self.client._server.wait(), TIMEOUT_S)
        with contextlib.suppress(Exception):
            await self.client.stop()
        if exc[0] is None and code != 0:
            raise AssertionError(f"aethc lsp exited with {code} after shutdown and exit")

    def uri(self, name):
        return (self.workspace / name).as_uri()

    async def open(self, name, text):
        """Opens a document (its text need not be on disk) and returns its diagnostics."""
        uri = self.uri(name)
        self._event(uri).clear()
        self.client.text_document_did_open(
            lsp.DidOpenTextDocumentParams(
                text_document=lsp.TextDocumentItem(uri=uri, language_id="aeth", version=1, text=text)
            )
        )
        await asyncio.wait_for(self._event(uri).wait(), TIMEOUT_S)
        return self.diagnostics[uri]

    async def change(self, name, text, version=2):
        uri = self.uri(name)
        self._event(uri).clear()
        self.client.text_document_did_change(
            lsp.DidChangeTextDocumentParams(
                text_document=lsp.VersionedTextDocumentIdentifier(uri=uri, version=version),
                content_changes=[lsp.TextDocumentContentChangeWholeDocument(text=text)],
            )
        )
        await asyncio.wait_for(self._event(uri).wait(), TIMEOUT_S)
        return self.diagnostics[uri]

    async def hover(self, name, line, character):
        return await self._at(self.client.text_document_hover_async, lsp.HoverParams, name, line, character)

    async def definition(self, name, line, character):
        return await self._at(
            self.client.text_document_definition_async, lsp.DefinitionParams, name, line, character
        )

    async def _at(self, request, params, name, line, character):
        """A request about one position of a document (hover, definition)."""
        return await asyncio.wait_for(
            request(
                params(
                    text_document=lsp.TextDocumentIdentifier(uri=self.uri(name)),
                    position=lsp.Position(line=line, character=character),
                )
            ),
            TIMEOUT_S,
        )

    async def symbols(self, name):
        return await asyncio.wait_for(
            self.client.text_document_document_symbol_async(
                lsp.DocumentSymbolParams(text_document=lsp.TextDocumentIdentifier(uri=self.uri(name)))
            ),
            TIMEOUT_S,
        )


def position_of(text, needle, occurrence=0):
    """The 0-based (line, character) of the start of the given occurrence of `needle`."""
    at = -1
    for _ in range(occurrence + 1):
        at = text.index(needle, at + 1)
    line = text.count("\n", 0, at)
    return line, at - (text.rfind("\n", 0, at) + 1)


def run(test):
    """Runs `test(aethc, workspace)` (a coroutine) with the arguments of the command line."""
    if len(sys.argv) != 3:
        sys.exit(f"usage: {sys.argv[0]} AETHC WORKSPACE_DIR")
    aethc, workspace = sys.argv[1], sys.argv[2]
    os.makedirs(workspace, exist_ok=True)
    asyncio.run(test(aethc, workspace))
    print("ok")
