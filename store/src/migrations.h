#pragma once
// The store's schema as numbered migrations, applied in order on open, each in its own transaction
// (docs/store.md). A migration is written once for both backends: {id} is an auto-numbered key,
// {real} a double and {blob} bytes, each replaced by the backend's own type.
#include "database.h"

namespace sb::store {

// The schema version the store holds: 0 for a new, empty database.
int storedSchemaVersion(Database& db);
// Brings the store up to `target`. Throws StoreError (store.h) when the store is newer than
// `target`; then nothing is changed.
void migrate(Database& db, int target, const std::string& byVersion);

}  // namespace sb::store
