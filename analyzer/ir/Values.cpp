// Values.cpp: value identity (see Values.h).
#include "ir/Values.h"

namespace fx::ir {
namespace {

// "[i][j]" of flat element `elem` of an array type (empty for a scalar).
std::string index_path(const Type *t, int64_t elem) {
  std::string s;
  for (; t->kind == Type::ArrayT; t = t->elem) {
    const int64_t per = t->elem->cells();
    s += "[" + std::to_string(elem / per) + "]";
    elem %= per;
  }
  return s;
}

const Type *element_type(const Type *t) {
  while (t->kind == Type::ArrayT)
    t = t->elem;
  return t;
}

} // namespace

int Values::intern(const CellInfo &ci, bool global) {
  auto [it, fresh] = by_name_.emplace(ci.name, static_cast<int>(infos_.size()));
  if (fresh) {
    ValueInfo v;
    v.name = ci.name;
    v.annot = ci.annot;
    v.scalar = ci.scalar;
    v.decl_loc = ci.decl_loc;
    v.global = global;
    infos_.push_back(std::move(v));
  }
  return it->second;
}

// Every cell of a struct: a scalar field's element is `Struct::field[i]`; a field of struct
// type (or an array of them) holds the values of that struct.
const std::vector<int> &Values::struct_cells(const StructType *st) {
  auto it = by_struct_.find(st);
  if (it != by_struct_.end())
    return it->second;
  std::vector<int> ids;
  for (const Field &f : st->fields) {
    const Type *et = element_type(f.type);
    for (int64_t e = 0; e < f.type->cells(); ++e) {
      if (et->kind == Type::StructT) {
        const int64_t per = et->cells();
        ids.push_back(struct_cells(et->st)[e % per]);
        continue;
      }
      CellInfo ci;
      ci.name = st->name + "::" + f.name + index_path(f.type, e);
      ci.annot = &f.annot;
      ci.scalar = et->scalar;
      ci.decl_loc = f.loc;
      ids.push_back(intern(ci, false));
      infos_[ids.back()].field = true;
    }
  }
  return by_struct_[st] = std::move(ids);
}

Values::Values(const Module &m) {
  for (const auto &st : m.structs)
    struct_cells(st.get());
  auto add_var = [&](const Var *v) {
    if (element_type(v->type)->kind == Type::StructT)
      return; // its cells are the struct's
    std::vector<int> ids;
    for (int64_t i = 0; i < v->type->cells(); ++i)
      ids.push_back(intern(describe_cell(v, i), v->kind == Var::Global));
    by_var_[v] = std::move(ids);
  };
  for (const Var *g : m.globals)
    add_var(g);
  for (const auto &f : m.functions) {
    for (const Var *p : f->params)
      add_var(p);
    std::vector<const Var *> locals;
    collect_locals(f->body, locals);
    for (const Var *v : locals)
      add_var(v);
    if (f->ret) {
      CellInfo ci;
      ci.name = f->name + "::return"; // the one place a result is named
      ci.annot = &f->ret_annot;
      ci.scalar = f->ret->scalar;
      ci.decl_loc = f->loc;
      const int id = intern(ci, false);
      infos_[id].result = true;
      by_result_[f.get()] = id;
    }
  }
}

int Values::in_struct(const StructType *st, int64_t cell) const {
  auto it = by_struct_.find(st);
  return it == by_struct_.end() || cell < 0 || cell >= static_cast<int64_t>(it->second.size()) ? -1
                                                                                               : it->second[cell];
}

int Values::cell(const Var *root, int64_t cell) const {
  const Type *et = element_type(root->type);
  if (et->kind == Type::StructT)
    return in_struct(et->st, cell % et->cells());
  auto it = by_var_.find(root);
  return it == by_var_.end() || cell < 0 || cell >= static_cast<int64_t>(it->second.size()) ? -1
                                                                                            : it->second[cell];
}

int Values::field(const StructType *st, int field, int64_t elem) const {
  return in_struct(st, st->fields[field].offset + elem);
}

int Values::result(const Function *fn) const {
  auto it = by_result_.find(fn);
  return it == by_result_.end() ? -1 : it->second;
}

int Values::find(const std::string &name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? -1 : it->second;
}

bool same_loaded_value(const Expr *a, const Expr *b) {
  if (a->op != Op::Load || b->op != Op::Load || a->place.root != b->place.root ||
      a->place.path.size() != b->place.path.size())
    return false;
  for (size_t i = 0; i < a->place.path.size(); ++i) {
    const PathStep &x = a->place.path[i], &y = b->place.path[i];
    if (x.field != y.field)
      return false;
    if (x.field < 0) {
      const Expr *p = x.index, *q = y.index;
      const bool same_const = p->op == Op::Const && q->op == Op::Const && p->value == q->value;
      const bool same_var = p->op == Op::Load && q->op == Op::Load && p->place.path.empty() &&
                            q->place.path.empty() && p->place.root == q->place.root;
      if (!same_const && !same_var)
        return false;
    }
  }
  return true;
}

} // namespace fx::ir
