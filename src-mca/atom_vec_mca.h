/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_ATOM_VEC_MCA_H
#define LMP_ATOM_VEC_MCA_H

#include "atom_vec_sphere.h"
#include "mca_bond_entry.h"

namespace LAMMPS_NS {

// atom_style mca: atom_style sphere + a per-automaton list of MCA bond entries (one
// MCA::BondEntry per partner: state, r0, shear history), each bond i-j stored twice, once in
// the list of i and once in the list of j.  Only owned automata carry their lists.
class AtomVecMCA : public AtomVecSphere {
 public:
  using Entry = MCA::BondEntry;
  static constexpr int DEFAULT_MAXBOND = 32;
  static constexpr int MAX_MAXBOND = 512;

  AtomVecMCA(class LAMMPS *);
  ~AtomVecMCA() override;

  void process_args(int, char **) override;
  void init() override;
  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  void pack_data_pre(int) override;
  void pack_restart_pre(int) override;
  void unpack_restart_init(int) override;

  // the entry list of local atom i: entries(i)[0 .. nentries(i) - 1]
  int nentries(int i) const { return nbond[i]; }
  Entry *entries(int i) { return reinterpret_cast<Entry *>(entry_words[i]); }
  const Entry *entries(int i) const { return reinterpret_cast<const Entry *>(entry_words[i]); }
  Entry &entry(int i, int m) { return entries(i)[m]; }

  // append an entry (zero history) to local atom i; returns its index, or -1 if the list is full
  int add_entry(int i, tagint partner, int state, double r0);
  // index of the entry of local atom i for partner, or -1
  int find_entry(int i, tagint partner) const;
  // drop the free entries of local atom i, keeping the order of the others
  void compact(int i);
  // remove all entries of local atom i
  void clear_entries(int i) { set_count(i, 0); }
  int maxbond() const { return bond_capacity; }
  // LAMMPS commands that delete atoms or change atom IDs (delete_atoms, reset_atom_ids) know
  // nothing of the partner IDs in the entries: lammps-mca's front ends of those commands call
  // remember_ids() before and rename_partners() after them.  rename_partners() gives every
  // entry its partner's new ID and removes the entries of partners that are gone; collective,
  // returns the number of entries removed (all ranks).
  void remember_ids();
  bigint rename_partners();
  // set when entries were read (data file, restart): fix mca/bonds checks the lists as a whole
  // at the next init (both sides of every pair present and agreeing)
  bool lists_unchecked = false;

 private:
  static constexpr int WORDS = sizeof(Entry) / sizeof(double);
  static constexpr int ROW_PADDING_WORDS = 64 / sizeof(double);
  // per atom: number of entries, and the same in doubles (the length LAMMPS's generic per-atom
  // machinery copies); per-atom rows of bond_capacity entries, registered as doubles so that
  // AtomVec moves them with their atoms (exchange, sort, restart).  Entries are read and
  // written only as Entry in this package, the doubles only by LAMMPS's copies (bit for bit).
  int *nbond;
  int *nword;
  tagint *id_before;    // the atom's ID when remember_ids() was last called (moves with it)
  double **entry_words;
  int bond_capacity;    // entries per row (atom_style mca maxbond N)
  int word_capacity;    // WORDS * bond_capacity + ROW_PADDING_WORDS
  void set_count(int i, int n)
  {
    nbond[i] = n;
    nword[i] = WORDS * n;
  }
  static int answer_renames(int, char *, int &, int *&, char *&, void *);
  // the entry rows on transparent huge pages: asked for (grow), or collapsed into them (run)
  void advise_huge_pages(bool collapse);
  void register_peratom();
  void unregister_peratom();
};

}    // namespace LAMMPS_NS

#endif
