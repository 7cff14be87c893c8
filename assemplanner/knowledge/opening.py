"""Choosing, opening and seeding a knowledge base: the one place above the store and ingest.

`open_knowledge_base` turns the options (`--kb`, `--endpoint`, their environment variables,
or neither) into a `KnowledgeBase`. A folder knowledge base read before anything was
ingested is built from the folder's documents first, and the packaged default follows the
packaged documents; both happen under the store's writer lock, inside the creation of the
store, so concurrent first users wait for one build instead of racing it (the store module
creates a store in a staging folder and moves it into place whole).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Callable, Iterable, Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.store import (
    STORE_DIRNAME,
    KnowledgeBase,
    LocalKnowledgeBase,
    RemoteKnowledgeBase,
    _is_document,
    default_home,
    packaged_kb_documents,
)


def open_knowledge_base(
    kb_dir: Optional[Path] = None,
    endpoint: Optional[str] = None,
    write: bool = False,
    progress: Optional[Callable[[str], None]] = None,
) -> KnowledgeBase:
    """The knowledge base the options name.

    - `endpoint` (or $ASSEMPLANNER_ENDPOINT): a remote SPARQL 1.1 server.
    - `kb_dir` (or $ASSEMPLANNER_KB): a folder; its store is `kb_dir/store`. Opened for reading
      before anything was ingested, the folder's documents are ingested first.
    - neither: the packaged default knowledge base, whose store lives under
      $ASSEMPLANNER_HOME (default ~/.local/share/assemplanner/default-kb) and is kept in step
      with the packaged documents.
    """
    endpoint = endpoint or os.environ.get("ASSEMPLANNER_ENDPOINT") or None
    if endpoint:
        return RemoteKnowledgeBase(endpoint)
    if kb_dir is None and os.environ.get("ASSEMPLANNER_KB"):
        kb_dir = Path(os.environ["ASSEMPLANNER_KB"])
    if kb_dir is not None:
        kb_dir = Path(kb_dir)
        if kb_dir.exists() and not kb_dir.is_dir():
            raise InputError("the knowledge base must be a folder", str(kb_dir))
        seed = [p for p in sorted(kb_dir.iterdir()) if _is_document(p)] if kb_dir.is_dir() else []
        if write:
            return LocalKnowledgeBase(kb_dir, write=True, on_create=_filler(seed))
        if seed and not (kb_dir / STORE_DIRNAME / "CURRENT").exists():
            # Build it once, under the lock; a concurrent first reader waits here, then finds it built.
            LocalKnowledgeBase(kb_dir, write=True, on_create=_filler(seed)).close()
        return LocalKnowledgeBase(kb_dir)
    folder = default_home() / "default-kb"
    docs = packaged_kb_documents()
    if write:
        return LocalKnowledgeBase(folder, write=True, on_create=_filler(docs))
    kb = LocalKnowledgeBase(folder)
    if _stale(kb, docs):
        kb.close()
        with LocalKnowledgeBase(folder, write=True, on_create=_filler(docs)) as writer:
            if not writer.created:  # another process may have synced it while we waited
                stale = _stale(writer, docs)
                if stale:
                    _ingest_own(writer, stale)
        kb = LocalKnowledgeBase(folder)
    return kb


def _stale(kb: KnowledgeBase, docs: list[Path]) -> list[Path]:
    known = {name: sha for name, (sha, _reader) in kb.fingerprints().items()}
    return [p for p in docs if known.get(p.name) != hashlib.sha256(p.read_bytes()).hexdigest()]


def _filler(paths: Iterable[Path]) -> Callable[[LocalKnowledgeBase], None]:
    paths = list(paths)

    def fill(kb: LocalKnowledgeBase) -> None:
        if paths:
            _ingest_own(kb, paths)

    return fill


def _ingest_own(kb: KnowledgeBase, paths: list[Path]) -> None:
    results = ingest_paths(kb, paths)
    failed = [r for r in results if r.status == "failed"]
    if failed:
        raise InputError(f"the knowledge base's own document does not load: {failed[0].error}", failed[0].path)
