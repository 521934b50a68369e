# QP solver backends (paths relative to cpp/).
list(APPEND PIVOTPLAN_SOURCES
  src/planner/qp/qp_solver.cpp
  src/planner/qp/proxqp_solver.cpp
  src/planner/qp/ipopt_qp_solver.cpp)
