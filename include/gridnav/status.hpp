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
  StartInInscribed = 7,  ///< costmap planning: the start lies in inscribed space (within the robot radius of an obstacle)
  GoalInInscribed = 8,   ///< costmap planning: the goal lies in inscribed space (within the robot radius of an obstacle)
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
    case Status::StartInInscribed: return "START_IN_INSCRIBED";
    case Status::GoalInInscribed: return "GOAL_IN_INSCRIBED";
  }
  return "UNKNOWN";
}

/// Outcome of a parameter check (every `validate()` of the core returns one): Success, or InvalidArgument
/// naming the first failing field and the rule it breaks. Both are string literals (no allocation), so the
/// Python layer raises its ValueError from them instead of repeating the checks.
struct Validation {
  Status status = Status::Success;  ///< Success or InvalidArgument
  const char* field = "";           ///< failing field, C++ member path ("limits.max_speed"); "" on success
  const char* rule = "";            ///< what the field must be ("must be finite and > 0"); "" on success
  bool ok() const { return status == Status::Success; }  ///< status == Success
  /// A failure of `field_name` against `rule_text` (both must be string literals or outlive the result).
  static Validation fail(const char* field_name, const char* rule_text) {
    return Validation{Status::InvalidArgument, field_name, rule_text};
  }
};

}  // namespace gridnav
