#include "lower/integrator_analysis.h"
#include "lower/integrator_ir_printer.h"
#include "lower/integrator_passes.h"

#include <algorithm>
#include <map>
#include <set>

namespace aether::lower {

namespace {

using namespace ir;

// combine's candidates with known forms get a copy of the loop body each, with weights that
// evaluate only the slots where they can differ; beyond this many, the run-time comparison
// keeps the code small.
constexpr size_t kMaxUnrolledCandidates = 8;

// A local path's form and what it depends on.
struct TrackedForm {
    PathForm form;
    std::set<const Variable*> roots;   // locals whose assignment invalidates it
    std::set<const Variable*> indices; // locals whose every change (an append, too) does
    int depth = 0;                     // the nesting of the body that declares the path
};

class Pairing {
public:
    explicit Pairing(const Integrator& integrator) : integrator_(integrator) {}

    Body Walk(const Body& body, int depth) {
        Body out;
        for (const StmtPtr& s : body) {
            out.push_back(Statement(s, depth));
        }
        return out == body ? body : out;
    }

private:
    StmtPtr Statement(const StmtPtr& s, int depth) {
        switch (s->kind) {
        case StmtKind::Declare: {
            std::optional<TrackedForm> form = FormOf(*s->operands[0]);
            if (form && s->variable->type.Is(TypeKind::Path)) {
                form->depth = depth;
                forms_[s->variable] = std::move(*form);
            }
            return s;
        }
        case StmtKind::Append:
            Appended(*s, depth);
            return s;
        case StmtKind::Sample:
            return s; // sampling changes no slot's strategy
        case StmtKind::Combine: {
            Forget(*s);
            StmtPtr paired = Pair(s);
            auto copy = std::make_shared<Stmt>(*paired);
            copy->body = Walk(s->body, depth + 1);
            Forget(*s);
            return copy->body == paired->body && paired == s ? s : StmtPtr(copy);
        }
        default:
            break;
        }
        // Loops repeat their bodies: what a body changes is unknown at its start, too.
        if (s->kind == StmtKind::While || s->kind == StmtKind::ForRange
            || s->kind == StmtKind::ForEach) {
            Forget(*s);
        }
        if (s->body.empty() && s->otherwise.empty()) {
            Forget(*s);
            return s;
        }
        auto copy = std::make_shared<Stmt>(*s);
        copy->body = Walk(s->body, depth + 1);
        copy->otherwise = Walk(s->otherwise, depth + 1);
        Forget(*s);
        return copy->body == s->body && copy->otherwise == s->otherwise ? s : StmtPtr(copy);
    }

    StmtPtr Pair(const StmtPtr& s) {
        std::vector<PathForm> forms;
        for (const ExprPtr& c : s->operands) {
            if (std::optional<TrackedForm> f = FormOf(*c)) {
                forms.push_back(std::move(f->form));
            }
        }
        if (forms.size() != s->operands.size() || forms.size() > kMaxUnrolledCandidates
            || LeavesLoop(s->body)) {
            return s;
        }
        std::optional<CandidatePairing> pairing = lower::PairCandidates(forms);
        if (!pairing) {
            return s;
        }
        auto result = std::make_shared<StaticPairing>();
        result->slotBase = pairing->base.empty() ? nullptr : bases_.at(pairing->base);
        result->pairing = std::move(*pairing);
        auto copy = std::make_shared<Stmt>(*s);
        copy->pairing = std::move(result);
        return copy;
    }

    // An index whose value stays the same while the locals it reads do: literals, locals,
    // parameters, arithmetic, min and max, and the size of a local path.
    bool PureIndex(const Expr& e, std::set<const Variable*>& reads) const {
        switch (e.kind) {
        case ExprKind::IntLiteral:
        case ExprKind::Parameter:
            return true;
        case ExprKind::Local:
            reads.insert(e.variable);
            return true;
        case ExprKind::Unary:
            return e.unaryOp == UnaryOp::Negate && PureIndex(*e.operands[0], reads);
        case ExprKind::Binary:
            return (e.binaryOp == BinaryOp::Add || e.binaryOp == BinaryOp::Sub
                    || e.binaryOp == BinaryOp::Mul)
                   && PureIndex(*e.operands[0], reads) && PureIndex(*e.operands[1], reads);
        case ExprKind::PathSize:
            if (e.operands[0]->kind != ExprKind::Local) {
                return false;
            }
            reads.insert(e.operands[0]->variable);
            return true;
        case ExprKind::Builtin:
            return (e.builtin == language::BuiltinId::Min || e.builtin == language::BuiltinId::Max)
                   && std::all_of(e.operands.begin(), e.operands.end(),
                                  [&](const ExprPtr& o) { return PureIndex(*o, reads); });
        default:
            return false;
        }
    }

    // A pure index as a base and a constant offset (n + 1: n and 1).
    std::optional<SlotIndex> IndexOf(const ExprPtr& e, std::set<const Variable*>& reads) {
        if (e->kind == ExprKind::IntLiteral) {
            return SlotIndex{"", e->integer};
        }
        if (e->kind == ExprKind::Binary
            && (e->binaryOp == BinaryOp::Add || e->binaryOp == BinaryOp::Sub)) {
            const ExprPtr& lhs = e->operands[0];
            const ExprPtr& rhs = e->operands[1];
            if (rhs->kind == ExprKind::IntLiteral) {
                std::optional<SlotIndex> i = IndexOf(lhs, reads);
                if (i) {
                    i->offset += e->binaryOp == BinaryOp::Add ? rhs->integer : -rhs->integer;
                }
                return i;
            }
            if (lhs->kind == ExprKind::IntLiteral && e->binaryOp == BinaryOp::Add) {
                std::optional<SlotIndex> i = IndexOf(rhs, reads);
                if (i) {
                    i->offset += lhs->integer;
                }
                return i;
            }
        }
        if (!PureIndex(*e, reads)) {
            return std::nullopt;
        }
        const std::string key = Print(integrator_, *e);
        bases_.emplace(key, e);
        return SlotIndex{key, 0};
    }

    // The form of a path expression: Path(), a slice of a local path, or a local path of
    // known form; none otherwise.
    std::optional<TrackedForm> FormOf(const Expr& e) {
        if (e.kind == ExprKind::Local) {
            const auto f = forms_.find(e.variable);
            return f == forms_.end() ? std::nullopt : std::optional<TrackedForm>(f->second);
        }
        if (e.kind == ExprKind::NewPath) {
            return TrackedForm{};
        }
        if ((e.kind != ExprKind::PathSlice && e.kind != ExprKind::PathSliceView)
            || e.operands[0]->kind != ExprKind::Local) {
            return std::nullopt;
        }
        const Variable* base = e.operands[0]->variable;
        TrackedForm tracked;
        const std::optional<SlotIndex> begin = IndexOf(e.operands[1], tracked.indices);
        const std::optional<SlotIndex> end = IndexOf(e.operands[2], tracked.indices);
        if (!begin || !end) {
            return std::nullopt;
        }
        const std::string root = base->name + "." + std::to_string(base->id);
        const auto f = forms_.find(base);
        std::optional<PathForm> sliced = SliceForm(
            f != forms_.end() ? f->second.form : PathForm{root, {}, {}, {}}, root, *begin, *end);
        if (!sliced) {
            return std::nullopt;
        }
        tracked.form = std::move(*sliced);
        if (tracked.form.root.empty()) {
            tracked.indices.clear(); // strategies, known: nothing they depend on
        } else {
            tracked.roots.insert(base);
        }
        return tracked;
    }

    void Appended(const Stmt& s, int depth) {
        const Variable* path = s.variable;
        // An append changes the path's size, which indices read.
        std::erase_if(forms_, [&](const auto& entry) {
            return entry.first != path && entry.second.indices.count(path);
        });
        const auto f = forms_.find(path);
        if (f == forms_.end()) {
            return;
        }
        // An append in a block inside the path's (a branch, which may not run) and one to a
        // full known path (an error at run time) leave a form that no longer describes it.
        if (f->second.depth != depth
            || (f->second.form.root.empty() && f->second.form.suffix.size() == kPathCapacity)) {
            forms_.erase(f);
        } else {
            f->second.form.suffix.push_back(s.strategy);
        }
    }

    // Forgets the forms a statement may change.
    void Forget(const Stmt& s) {
        std::erase_if(forms_, [&](const auto& entry) {
            const TrackedForm& f = entry.second;
            return Changes(s, entry.first, Change::Mutating)
                   || std::any_of(
                       f.roots.begin(), f.roots.end(),
                       [&](const Variable* r) { return Changes(s, r, Change::Assigning); })
                   || std::any_of(f.indices.begin(), f.indices.end(), [&](const Variable* n) {
                          return Changes(s, n, Change::Mutating);
                      });
        });
    }

    const Integrator& integrator_;
    std::map<const Variable*, TrackedForm> forms_;
    std::map<std::string, ExprPtr> bases_; // a slot index's base by its text
};

} // namespace

void PairCandidates(Integrator& integrator) {
    for (Function& f : integrator.functions) {
        Pairing pairing(integrator);
        f.body = pairing.Walk(f.body, 0);
    }
}

} // namespace aether::lower
