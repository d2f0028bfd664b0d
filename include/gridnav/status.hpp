#pragma once
/// \file status.hpp
/// Status codes returned by every gridnav planner and parser (the core never throws).

#include <cstdint>

namespace gridnav {

/// Outcome of a planning query or a parse, as OMPL's PlannerStatus.
enum class Status : std::uint8_t {
  Success = 0,         ///< a path (or parsed object) was produced
  NoPath = 1,          ///< the search space was exhausted without reaching the goal
  InvalidStart = 2,    ///< start outside the grid or on a blocked cell
  InvalidGoal = 3,     ///< goal outside the grid or on a blocked cell
  BudgetExceeded = 4,  ///< max_expansions or time_limit_s reached first
  InvalidArgument = 5, ///< a parameter is out of its documented range
  ParseError = 6,      ///< malformed input file / buffer
};

/// Short upper-case name of a status ("SUCCESS", "NO_PATH", ...).
inline const char* status_name(Status s) {
  switch (s) {
    case Status::Success: return "SUCCESS";
    case Status::NoPath: return "NO_PATH";
    case Status::InvalidStart: return "INVALID_START";
    case Status::InvalidGoal: return "INVALID_GOAL";
    case Status::BudgetExceeded: return "BUDGET_EXCEEDED";
    case Status::InvalidArgument: return "INVALID_ARGUMENT";
    case Status::ParseError: return "PARSE_ERROR";
  }
  return "UNKNOWN";
}

}  // namespace gridnav
