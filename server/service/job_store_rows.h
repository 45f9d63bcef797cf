// Inside the job store (job_store*.cc only): the jobs table's columns as read_record reads them,
// shared by the files the store's statements are split into.
#pragma once

#include "server/service/job.h"
#include "server/service/sqlite_db.h"

namespace slopesph::service::store_rows {

// The jobs columns of every SELECT and RETURNING, in the order read_record reads them.
extern const char* const kColumns;
// A row of kColumns; a JSON column that cannot be decoded is noted in JobRecord::unreadable.
JobRecord read_record(const Statement& row);

}  // namespace slopesph::service::store_rows
