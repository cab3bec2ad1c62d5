// Values.h: value identity, computed once per module.
//
// A value is a scalar cell a number lives in, named in the contract's forms
// (architecture.md): `function::var[i]` for a parameter or local, `Struct::field[i][j]` for a
// field of the innermost struct holding the cell (one value wherever the type is used: every
// role the type plays shares it), `table[i]` for a global, `function::return` for a
// function's result. Every stage asks this table for a value by what it is (a variable's
// cell, a struct field's element, a function's result); none builds a name from strings.
// A name is looked up only where it comes from outside (a CSV header, an accepted report).
#ifndef FX_IR_VALUES_H
#define FX_IR_VALUES_H

#include "ir/IR.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fx::ir {

struct ValueInfo {
  std::string name;
  const Annot *annot = nullptr; // the annotation that governs it (the field's, the variable's)
  Scalar scalar = Scalar::Real;
  SrcLoc decl_loc;
  bool global = false;          // a constant table's cell
  bool result = false;          // a function's result
  bool field = false;           // a struct field's cell
};

class Values {
public:
  explicit Values(const Module &m);
  // The value cell `cell` (flat, in declaration order) of a variable lives in.
  int cell(const Var *root, int64_t cell) const;
  // Element `elem` (flat cell) of field `field` of a struct type (of a field of struct type:
  // the value of that struct the cell lives in).
  int field(const StructType *st, int field, int64_t elem) const;
  // A function's result; -1 for a void function.
  int result(const Function *fn) const;
  // A value by its name, for names from outside the module; -1 if none.
  int find(const std::string &name) const;
  const ValueInfo &info(int id) const { return infos_[id]; }
  int size() const { return static_cast<int>(infos_.size()); }

  // The value flat cell `cell` of an object of struct type `st` lives in.
  int in_struct(const StructType *st, int64_t cell) const;

private:
  int intern(const CellInfo &ci, bool global);
  const std::vector<int> &struct_cells(const StructType *st);
  std::vector<ValueInfo> infos_;
  std::map<std::string, int> by_name_;
  std::map<const StructType *, std::vector<int>> by_struct_; // per flat cell of the struct
  std::map<const Var *, std::vector<int>> by_var_;           // variables not of struct type
  std::map<const Function *, int> by_result_;
};

// Two loads of one place (the same variable, field path, and constant or loop-variable
// indices): one value read twice (a · a of it is a square).
bool same_loaded_value(const Expr *a, const Expr *b);

// A value's name without its indices ("VsSplit::S[1][2]" -> "VsSplit::S"): the array it is in.
inline std::string without_index(const std::string &name) { return name.substr(0, name.find('[')); }

} // namespace fx::ir

#endif // FX_IR_VALUES_H
