"""The knowledge graph: vocabulary, readers, document model, store, ingest, validation, retrieval and QA."""
