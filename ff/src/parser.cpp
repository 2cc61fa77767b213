// PDDL parser: S-expressions to the lifted task, with every error naming file, line and column.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "ff/pddl.h"
#include "sexpr.h"

namespace ff::pddl {

bool Task::is_subtype(int type, int ancestor) const {
  for (int t = type; t >= 0; t = types[t].parent)
    if (t == ancestor) return true;
  return ancestor == 0;
}

bool Task::object_has_type(int object, const std::vector<int>& allowed) const {
  for (int t : allowed)
    if (is_subtype(objects[object].type, t)) return true;
  return false;
}

std::vector<int> Task::objects_of(const std::vector<int>& allowed) const {
  std::vector<int> result;
  for (int o = 0; o < static_cast<int>(objects.size()); ++o)
    if (object_has_type(o, allowed)) result.push_back(o);
  return result;
}

namespace {
template <class T>
int find_by_name(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int Task::find_object(const std::string& name) const { return find_by_name(objects, name); }
int Task::find_predicate(const std::string& name) const { return find_by_name(predicates, name); }
int Task::find_action(const std::string& name) const { return find_by_name(actions, name); }

const char* kind_of_file(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

namespace {

[[noreturn]] void refuse(const std::string& path, mode_t mode) {
  throw Error(Location{path, 0, 0}, std::string("is ") + kind_of_file(mode) +
                                        ", not a PDDL file: only regular files are read");
}

}  // namespace

std::string read_file(const std::string& path, Budget* budget) {
  // Looked at before opening, so that a device is never opened and a FIFO never waited on; looked
  // at again on the open file, in case the path changed in between. POSIX calls, not iostreams:
  // a small task's whole run is a few milliseconds.
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw Error(Location{path, 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) refuse(path, st.st_mode);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw Error(Location{path, 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
  struct Closer { int fd; ~Closer() { ::close(fd); } } closer{fd};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) refuse(path, st.st_mode);
  std::string text;
  if (budget) budget->charge(static_cast<size_t>(st.st_size), "reading the input");
  text.reserve(static_cast<size_t>(st.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw Error(Location{path, 0, 0}, std::string("cannot read file: ") + std::strerror(errno));
    if (got == 0) break;
    if (budget && text.size() + static_cast<size_t>(got) > static_cast<size_t>(st.st_size))
      budget->charge(static_cast<size_t>(got), "reading the input");  // a file that grows, e.g. under /proc
    text.append(buffer, static_cast<size_t>(got));
  }
  return text;
}

namespace {

const std::set<std::string> kSupported = {
    ":strips", ":typing", ":constants", ":negative-preconditions", ":equality",
    ":disjunctive-preconditions", ":existential-preconditions", ":universal-preconditions",
    ":quantified-preconditions", ":conditional-effects", ":adl"};
const std::set<std::string> kRefused = {
    ":fluents", ":numeric-fluents", ":object-fluents", ":derived-predicates", ":durative-actions",
    ":duration-inequalities", ":continuous-effects", ":timed-initial-literals", ":preferences",
    ":constraints", ":time"};

class Parser {
 public:
  // :action-costs declared in the domain also allows (= (total-cost) 0) and :metric in the problem.
  Parser(Task& task, Budget* budget)
      : task_(task),
        budget_(budget),
        has_action_costs_(std::find(task.requirements.begin(), task.requirements.end(), ":action-costs") !=
                          task.requirements.end()) {
    for (size_t i = 0; i < task.objects.size(); ++i) object_index_.emplace(task.objects[i].name, static_cast<int>(i));
    for (size_t i = 0; i < task.predicates.size(); ++i) predicate_index_.emplace(task.predicates[i].name, static_cast<int>(i));
  }

  // Sections are handled as each closes and then dropped, so that no whole tree is held.
  void domain(const std::string& text, const std::string& file) {
    if (task_.types.empty()) task_.types.push_back({"object", -1});
    read_definition(text, file, "domain", [&](const SExpr& section) { domain_section(section); });
  }

  void problem(const std::string& text, const std::string& file) {
    bool have_goal = false;
    SExpr root = read_definition(text, file, "problem", [&](const SExpr& section) {
      have_goal = problem_section(section) || have_goal;
    });
    if (!have_goal) throw Error(root.where(), "problem has no (:goal ...)");
  }

 private:
  // Reads (define (KIND NAME) SECTION...), calling handle on every section in order; the items of
  // (:init ...) are streamed to init_atom one by one (a 10 MB problem is mostly them).
  template <class Handle>
  SExpr read_definition(const std::string& text, const std::string& file, const char* kind, Handle handle) {
    bool defined = false;
    SExprStream stream;
    stream.budget = budget_;
    stream.on_section = [&](const SExpr& root, const SExpr& section) {
      if (!defined) { expect_define(root, kind, kind == std::string("domain") ? task_.domain_name : task_.problem_name); defined = true; }
      handle(section);
    };
    stream.streamed = ":init";
    stream.on_item = [&](const SExpr& item) { init_atom(item); };
    SExpr root = read_sexpr(text, file, stream);
    if (!defined) expect_define(root, kind, kind == std::string("domain") ? task_.domain_name : task_.problem_name);
    for (size_t i = 2; i < root.items.size(); ++i) handle(root.items[i]);  // items that are not sections: errors
    return root;
  }

  void domain_section(const SExpr& section) {
    if (!section.is_list || section.items.empty() || section.items[0].is_list)
      throw Error(section.where(), "expected a domain section such as (:predicates ...) or (:action ...)");
    const std::string& key = section.items[0].atom;
    if (key == ":requirements") requirements(section);
    else if (key == ":types") types(section);
    else if (key == ":constants") objects(section);
    else if (key == ":predicates") predicates(section);
    else if (key == ":functions") functions(section);
    else if (key == ":action") action(section);
    else if (key == ":derived") throw Error(section.where(), "derived predicates (:derived) are not supported");
    else if (key == ":durative-action") throw Error(section.where(), "durative actions are not supported");
    else if (key == ":constraints") throw Error(section.where(), "constraints (:constraints) are not supported");
    else throw Error(section.items[0].where(), "unknown domain section " + quoted(key));
  }

  // Returns true for the goal section.
  bool problem_section(const SExpr& section) {
    if (!section.is_list || section.items.empty() || section.items[0].is_list)
      throw Error(section.where(), "expected a problem section such as (:objects ...) or (:goal ...)");
    const std::string& key = section.items[0].atom;
    if (key == ":domain") {
      if (section.items.size() != 2 || section.items[1].is_list)
        throw Error(section.where(), "expected (:domain NAME)");
      if (section.items[1].atom != task_.domain_name)
        task_.warnings.push_back(location_text(section.items[1].where()) + "problem names domain " +
                                 quoted(section.items[1].atom) + " but the domain is " + quoted(task_.domain_name));
    } else if (key == ":requirements") requirements(section);
    else if (key == ":objects") objects(section);
    else if (key == ":init") {
      for (size_t i = 1; i < section.items.size(); ++i) init_atom(section.items[i]);  // what was not streamed
    } else if (key == ":goal") {
      if (section.items.size() != 2) throw Error(section.where(), "expected (:goal FORMULA)");
      scope_.clear();
      task_.goal = formula(section.items[1], task_.goal_variables);
      return true;
    } else if (key == ":metric") {
      if (!has_action_costs_) throw Error(section.where(), "(:metric ...) needs :action-costs; numeric planning is not supported");
    } else if (key == ":constraints") throw Error(section.where(), "constraints (:constraints) are not supported");
    else throw Error(section.items[0].where(), "unknown problem section " + quoted(key));
    return false;
  }

  static std::string location_text(const Location& w) {
    return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": ";
  }

  void expect_define(const SExpr& root, const char* kind, std::string& name) {
    if (!root.starts_with("define")) throw Error(root.where(), std::string("expected (define (") + kind + " NAME) ...)");
    if (root.items.size() < 2 || !root.items[1].starts_with(kind) || root.items[1].items.size() != 2 ||
        root.items[1].items[1].is_list)
      throw Error(root.items.size() > 1 ? root.items[1].where() : root.where(),
                  std::string("expected (") + kind + " NAME) after 'define'");
    name = root.items[1].items[1].atom;
  }

  const std::string& symbol(const SExpr& e, const char* what) {
    if (e.is_list) throw Error(e.where(), std::string("expected ") + what + ", found a list");
    return e.atom;
  }

  void requirements(const SExpr& section) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const std::string& r = symbol(section.items[i], "a requirement such as :strips");
      if (r == ":action-costs") {
        has_action_costs_ = true;
        task_.warnings.push_back(location_text(section.items[i].where()) + ":action-costs accepted; costs are ignored");
      } else if (kRefused.count(r)) {
        throw Error(section.items[i].where(), "requirement " + r + " is not supported");
      } else if (!kSupported.count(r)) {
        throw Error(section.items[i].where(), "unknown requirement " + quoted(r));
      }
      task_.requirements.push_back(r);
    }
  }

  int type_named(const SExpr& e, bool create) {
    const std::string& name = symbol(e, "a type name");
    int t = find_by_name(task_.types, name);
    if (t >= 0) return t;
    if (!create) throw Error(e.where(), "undefined type " + quoted(name));
    task_.types.push_back({name, 0});
    return static_cast<int>(task_.types.size()) - 1;
  }

  std::vector<int> type_spec(const SExpr& e) {
    if (e.starts_with("either")) {
      std::vector<int> result;
      for (size_t i = 1; i < e.items.size(); ++i) result.push_back(type_named(e.items[i], false));
      if (result.empty()) throw Error(e.where(), "(either) needs at least one type");
      return result;
    }
    return {type_named(e, false)};
  }

  // A typed list "a b - t c - (either u v) d": calls add(name item, types) for each name.
  template <class Add>
  void typed_list(const SExpr& list, size_t first, Add add) {
    std::vector<const SExpr*> pending;
    for (size_t i = first; i < list.items.size(); ++i) {
      const SExpr& e = list.items[i];
      if (e.is("-")) {
        if (i + 1 >= list.items.size()) throw Error(e.where(), "expected a type after '-'");
        if (pending.empty()) throw Error(e.where(), "'-' with no names before it");
        std::vector<int> types = type_spec(list.items[++i]);
        for (const SExpr* p : pending) add(*p, types);
        pending.clear();
      } else {
        symbol(e, "a name");
        pending.push_back(&e);
      }
    }
    for (const SExpr* p : pending) add(*p, std::vector<int>{0});
  }

  void types(const SExpr& section) {
    std::vector<const SExpr*> pending;
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& e = section.items[i];
      if (e.is("-")) {
        if (i + 1 >= section.items.size() || section.items[i + 1].is_list)
          throw Error(e.where(), "expected a parent type name after '-' ((either ...) is not allowed here)");
        int parent = type_named(section.items[++i], true);
        for (const SExpr* p : pending) set_parent(*p, parent);
        pending.clear();
      } else {
        pending.push_back(&e);
        type_named(e, true);
      }
    }
  }

  void set_parent(const SExpr& e, int parent) {
    int t = type_named(e, true);
    if (t == 0) throw Error(e.where(), "type 'object' cannot have a parent");
    for (int a = parent; a >= 0; a = task_.types[a].parent)
      if (a == t) throw Error(e.where(), "type " + quoted(e.atom) + " would be its own ancestor");
    task_.types[t].parent = parent;
  }

  void objects(const SExpr& section) {
    typed_list(section, 1, [&](const SExpr& name, const std::vector<int>& types) {
      if (types.size() != 1) throw Error(name.where(), "an object has one type, not (either ...)");
      if (name.atom.empty() || name.atom[0] == '?') throw Error(name.where(), "expected an object name, found " + quoted(name.atom));
      auto [it, added] = object_index_.emplace(name.atom, static_cast<int>(task_.objects.size()));
      if (!added) {
        if (task_.objects[it->second].type != types[0])
          throw Error(name.where(), "object " + quoted(name.atom) + " is declared twice with different types");
        return;
      }
      task_.objects.push_back({name.atom, types[0]});
    });
  }

  void predicates(const SExpr& section) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& p = section.items[i];
      if (!p.is_list || p.items.empty() || p.items[0].is_list)
        throw Error(p.where(), "expected a predicate declaration such as (on ?x ?y)");
      if (!predicate_index_.emplace(p.items[0].atom, static_cast<int>(task_.predicates.size())).second)
        throw Error(p.where(), "predicate " + quoted(p.items[0].atom) + " is declared twice");
      Predicate pred{p.items[0].atom, {}};
      typed_list(p, 1, [&](const SExpr& var, const std::vector<int>& types) {
        if (var.atom[0] != '?') throw Error(var.where(), "expected a variable such as ?x, found " + quoted(var.atom));
        pred.arg_types.push_back(types);
      });
      task_.predicates.push_back(std::move(pred));
    }
  }

  void functions(const SExpr& section) {
    if (!has_action_costs_) throw Error(section.where(), "(:functions ...) (numeric fluents) is not supported");
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& f = section.items[i];
      if (f.is("-") || f.is("number")) continue;
      if (!f.starts_with("total-cost") || f.items.size() != 1)
        throw Error(f.where(), "only the function (total-cost) of :action-costs is supported");
    }
  }

  int declare_variable(const SExpr& name, const std::vector<int>& types, std::vector<Variable>& slots) {
    if (name.atom.size() < 2 || name.atom[0] != '?')
      throw Error(name.where(), "expected a variable such as ?x, found " + quoted(name.atom));
    slots.push_back({name.atom, types});
    int slot = static_cast<int>(slots.size()) - 1;
    scope_.push_back({name.atom, slot});
    return slot;
  }

  std::vector<int> variable_list(const SExpr& list, std::vector<Variable>& slots) {
    if (!list.is_list) throw Error(list.where(), "expected a list of variables such as (?x - type)");
    std::vector<int> bound;
    std::unordered_set<std::string> names;
    typed_list(list, 0, [&](const SExpr& var, const std::vector<int>& types) {
      if (!names.insert(var.atom).second)  // (?a ?b ?a): which ?a an atom means would be a guess
        throw Error(var.where(), "variable " + quoted(var.atom) + " is declared twice in one list");
      bound.push_back(declare_variable(var, types, slots));
    });
    return bound;
  }

  Term term(const SExpr& e) {
    const std::string& name = symbol(e, "a variable or an object");
    if (!name.empty() && name[0] == '?') {
      for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
        if (it->first == name) return {true, it->second};
      throw Error(e.where(), "undefined variable " + quoted(name));
    }
    const auto found = object_index_.find(name);
    const int o = found == object_index_.end() ? -1 : found->second;
    if (o < 0) throw Error(e.where(), "undefined object or constant " + quoted(name));
    return {false, o};
  }

  int predicate_use(const SExpr& e, std::vector<Term>& args) {
    const std::string& name = e.items[0].atom;
    const auto found = predicate_index_.find(name);
    const int p = found == predicate_index_.end() ? -1 : found->second;
    if (p < 0) throw Error(e.items[0].where(), "undefined predicate " + quoted(name));
    size_t arity = task_.predicates[p].arg_types.size();
    if (e.items.size() - 1 != arity)
      throw Error(e.where(), "predicate " + quoted(name) + " takes " + std::to_string(arity) + " argument(s), given " +
                               std::to_string(e.items.size() - 1));
    for (size_t i = 1; i < e.items.size(); ++i) args.push_back(term(e.items[i]));
    return p;
  }

  Formula formula(const SExpr& e, std::vector<Variable>& slots) {
    Formula f;
    f.where = e.where();
    if (!e.is_list) throw Error(e.where(), "expected a formula in parentheses, found " + quoted(e.atom));
    if (e.items.empty()) return f;  // () is true
    if (e.items[0].is_list) throw Error(e.items[0].where(), "expected a connective or predicate name");
    const std::string& head = e.items[0].atom;
    size_t n = e.items.size() - 1;
    auto children = [&](size_t expected) {
      if (expected && n != expected)
        throw Error(e.where(), quoted(head) + " takes " + std::to_string(expected) + " argument(s), given " + std::to_string(n));
      for (size_t i = 1; i < e.items.size(); ++i) f.children.push_back(formula(e.items[i], slots));
    };
    if (head == "and") { f.kind = FormulaKind::And; children(0); }
    else if (head == "or") { f.kind = FormulaKind::Or; children(0); }
    else if (head == "not") { f.kind = FormulaKind::Not; children(1); }
    else if (head == "imply") { f.kind = FormulaKind::Imply; children(2); }
    else if (head == "exists" || head == "forall") {
      f.kind = head == "exists" ? FormulaKind::Exists : FormulaKind::Forall;
      if (n != 2) throw Error(e.where(), "expected (" + head + " (VARIABLES) FORMULA)");
      size_t depth = scope_.size();
      f.bound = variable_list(e.items[1], slots);
      f.children.push_back(formula(e.items[2], slots));
      scope_.resize(depth);
    } else if (head == "=") {
      if (n != 2) throw Error(e.where(), "'=' takes 2 arguments, given " + std::to_string(n));
      if (e.items[1].is_list || e.items[2].is_list)
        throw Error(e.where(), "numeric comparisons are not supported; '=' compares two objects");
      f.kind = FormulaKind::Equal;
      f.args = {term(e.items[1]), term(e.items[2])};
    } else if (head == "preference") {
      throw Error(e.where(), "preferences (preference NAME FORMULA) are not supported (:preferences)");
    } else if (head == "<" || head == ">" || head == "<=" || head == ">=") {
      throw Error(e.where(), "numeric comparison " + quoted(head) + " is not supported");
    } else {
      f.kind = FormulaKind::Atom;
      f.predicate = predicate_use(e, f.args);
    }
    return f;
  }

  static Formula conjoin(const Formula& a, const Formula& b) {
    if (a.kind == FormulaKind::True) return b;
    if (b.kind == FormulaKind::True) return a;
    Formula f;
    f.kind = FormulaKind::And;
    f.where = b.where;
    f.children = {a, b};
    return f;
  }

  void effect(const SExpr& e, Action& a, const std::vector<int>& forall, const Formula& condition) {
    if (!e.is_list) throw Error(e.where(), "expected an effect in parentheses, found " + quoted(e.atom));
    if (e.items.empty()) return;
    if (e.items[0].is_list) throw Error(e.items[0].where(), "expected an effect such as (and ...) or (not ...)");
    const std::string& head = e.items[0].atom;
    if (head == "and") {
      for (size_t i = 1; i < e.items.size(); ++i) effect(e.items[i], a, forall, condition);
    } else if (head == "forall") {
      if (e.items.size() != 3) throw Error(e.where(), "expected (forall (VARIABLES) EFFECT)");
      size_t depth = scope_.size();
      std::vector<int> vars = forall;
      for (int v : variable_list(e.items[1], a.variables)) vars.push_back(v);
      effect(e.items[2], a, vars, condition);
      scope_.resize(depth);
    } else if (head == "when") {
      if (e.items.size() != 3) throw Error(e.where(), "expected (when CONDITION EFFECT)");
      effect(e.items[2], a, forall, conjoin(condition, formula(e.items[1], a.variables)));
    } else if (head == "increase" || head == "decrease" || head == "assign" || head == "scale-up" || head == "scale-down") {
      if (!(has_action_costs_ && head == "increase"))
        throw Error(e.where(), "numeric effect " + quoted(head) + " is not supported");
    } else {
      Effect eff;
      eff.forall = forall;
      eff.condition = condition;
      eff.where = e.where();
      const SExpr* atom = &e;
      if (head == "not") {
        if (e.items.size() != 2 || !e.items[1].is_list || e.items[1].items.empty() || e.items[1].items[0].is_list)
          throw Error(e.where(), "expected (not (PREDICATE ARGS...)) in an effect");
        eff.is_delete = true;
        atom = &e.items[1];
      }
      if (atom->items[0].is("=")) throw Error(atom->where(), "'=' cannot be an effect");
      eff.predicate = predicate_use(*atom, eff.args);
      a.effects.push_back(std::move(eff));
    }
  }

  void action(const SExpr& section) {
    if (section.items.size() < 2 || section.items[1].is_list) throw Error(section.where(), "expected (:action NAME ...)");
    Action a;
    a.name = section.items[1].atom;
    a.where = section.where();
    if (task_.find_action(a.name) >= 0) throw Error(section.items[1].where(), "action " + quoted(a.name) + " is defined twice");
    scope_.clear();
    for (size_t i = 2; i < section.items.size(); i += 2) {
      const SExpr& key = section.items[i];
      if (i + 1 >= section.items.size()) throw Error(key.where(), "expected a value after " + quoted(key.atom));
      const SExpr& value = section.items[i + 1];
      if (key.is(":parameters")) {
        variable_list(value, a.variables);
        a.num_parameters = static_cast<int>(a.variables.size());
      } else if (key.is(":precondition")) {
        a.precondition = formula(value, a.variables);
      } else if (key.is(":effect")) {
        effect(value, a, {}, Formula{});
      } else {
        throw Error(key.where(), "expected :parameters, :precondition or :effect, found " + quoted(key.atom));
      }
    }
    task_.actions.push_back(std::move(a));
  }

  void init_atom(const SExpr& e) {
    if (budget_) budget_->tick("parsing");
    if (has_action_costs_ && e.is_list && !e.items.empty() && e.items[0].is("=")) return;  // (= (total-cost) 0)
    Atom atom = ground_atom(e);
    if (budget_) budget_->charge(sizeof(Atom) + 16 + atom.args.size() * sizeof(int), "parsing");
    task_.init.push_back(std::move(atom));
  }

 public:
  // A ground atom of the task's predicates and objects, as (:init ...) takes it.
  Atom ground_atom(const SExpr& e) {
    if (!e.is_list || e.items.empty() || e.items[0].is_list)
      throw Error(e.where(), "expected a ground atom such as (on a b)");
    if (e.items[0].is("=")) throw Error(e.where(), "numeric initial values are not supported");
    if (e.items[0].is("not")) throw Error(e.where(), "negated initial facts are not needed: the initial state is closed-world");
    if (e.items[0].is("at") && e.items.size() == 3 && !e.items[1].is_list && e.items[2].is_list &&
        e.items[1].atom.find_first_not_of("0123456789.") == std::string::npos)
      throw Error(e.where(), "timed initial literals (at TIME LITERAL) are not supported (:timed-initial-literals)");
    std::vector<Term> args;
    Atom atom;
    atom.predicate = predicate_use(e, args);
    atom.args.reserve(args.size());
    for (size_t k = 0; k < args.size(); ++k) {
      if (args[k].is_variable) throw Error(e.items[k + 1].where(), "variables are not allowed in :init");
      atom.args.push_back(args[k].index);
    }
    return atom;
  }

 private:
  Task& task_;
  Budget* budget_;  // may be null
  std::unordered_map<std::string, int> object_index_, predicate_index_;  // names of task_'s objects, predicates
  std::vector<std::pair<std::string, int>> scope_;
  bool has_action_costs_;
};

}  // namespace

void parse_domain(const std::string& text, const std::string& file, Task& task, Budget* budget) {
  Parser(task, budget).domain(text, file);
}

void parse_problem(const std::string& text, const std::string& file, Task& task, Budget* budget) {
  Parser(task, budget).problem(text, file);
}

Atom parse_atom(const std::string& text, const std::string& name, const Task& task) {
  const SExpr e = read_sexpr(text, name);
  return Parser(const_cast<Task&>(task), nullptr).ground_atom(e);  // ground_atom only reads the task
}

bool is_text(const std::string& domain_or_problem) {
  const size_t first = domain_or_problem.find_first_not_of(" \t\n\r\f\v");
  return first != std::string::npos && (domain_or_problem[first] == '(' || domain_or_problem[first] == ';');
}

Task parse(const std::string& domain_text, const std::string& domain_file, const std::string& problem_text,
           const std::string& problem_file, Budget* budget) {
  Task task;
  parse_domain(domain_text, domain_file, task, budget);
  parse_problem(problem_text, problem_file, task, budget);
  return task;
}

}  // namespace ff::pddl
