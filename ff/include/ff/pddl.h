// Lifted PDDL task: what the parser produces and the grounder and validator consume.
#pragma once
#include <string>
#include <vector>

#include "ff/error.h"
#include "ff/limits.h"

namespace ff::pddl {

// A term is a variable slot of the enclosing action (or goal) or an object index.
struct Term {
  bool is_variable = false;
  int index = 0;
};

struct Variable {
  std::string name;
  std::vector<int> types;  // a union of types: one, or several for (either ...)
};

enum class FormulaKind { True, False, Atom, Equal, Not, And, Or, Imply, Exists, Forall };

struct Formula {
  FormulaKind kind = FormulaKind::True;
  int predicate = -1;               // Atom
  std::vector<Term> args;           // Atom, Equal
  std::vector<Formula> children;    // Not: 1, Imply: 2, Exists/Forall: 1, And/Or: any
  std::vector<int> bound;           // Exists/Forall: the variable slots they bind
  Location where;
};

// One literal effect, possibly under forall variables and a condition.
struct Effect {
  std::vector<int> forall;          // variable slots bound by enclosing foralls
  Formula condition;                // True when unconditional
  bool is_delete = false;
  int predicate = -1;
  std::vector<Term> args;
  Location where;
};

struct Action {
  std::string name;
  int num_parameters = 0;
  std::vector<Variable> variables;  // slots: parameters first, then quantified variables
  Formula precondition;
  std::vector<Effect> effects;
  Location where;
};

struct Type {
  std::string name;
  int parent = -1;                  // -1 for "object"
};

struct Predicate {
  std::string name;
  std::vector<std::vector<int>> arg_types;
};

struct Object {
  std::string name;
  int type = 0;
};

struct Atom {
  int predicate = -1;
  std::vector<int> args;            // object indices
};

struct Task {
  std::string domain_name, problem_name;
  std::vector<std::string> requirements;
  std::vector<std::string> warnings;
  std::vector<Type> types;          // types[0] is "object"
  std::vector<Predicate> predicates;
  std::vector<Object> objects;      // domain constants, then problem objects
  std::vector<Action> actions;
  std::vector<Atom> init;
  Formula goal;
  std::vector<Variable> goal_variables;  // slots of quantifiers in the goal

  bool is_subtype(int type, int ancestor) const;
  bool object_has_type(int object, const std::vector<int>& types) const;
  std::vector<int> objects_of(const std::vector<int>& types) const;
  int find_object(const std::string& name) const;
  int find_predicate(const std::string& name) const;
  int find_action(const std::string& name) const;
};

// Parses domain then problem into one task. Throws ff::Error naming file, line and column, and
// LimitReached when the budget (may be null) runs out.
Task parse(const std::string& domain_text, const std::string& domain_file,
           const std::string& problem_text, const std::string& problem_file, Budget* budget = nullptr);
void parse_domain(const std::string& text, const std::string& file, Task& task, Budget* budget = nullptr);
void parse_problem(const std::string& text, const std::string& file, Task& task, Budget* budget = nullptr);

// One ground atom such as "(on a b)" of the task's predicates and objects, read as (:init ...)
// reads its atoms; `name` stands for the text in error messages. Throws ff::Error.
Atom parse_atom(const std::string& text, const std::string& name, const Task& task);

// The one rule by which a domain or problem given to ff_node is PDDL text or a file path: text
// when its first character other than white space is '(' or ';' (a comment), as every PDDL file
// starts; anything else is a path.
bool is_text(const std::string& domain_or_problem);

// The contents of a regular file (a symbolic link to one is fine). Devices, FIFOs, sockets and
// directories are refused without being read (or, for a FIFO, waited on). Throws ff::Error when
// unreadable, LimitReached when the file alone exceeds the budget's memory.
std::string read_file(const std::string& path, Budget* budget = nullptr);
// What a file of this st_mode is, for messages: "a directory", "a FIFO", ...
const char* kind_of_file(unsigned mode);

}  // namespace ff::pddl
