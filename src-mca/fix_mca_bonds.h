/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mca/bonds,FixMCABonds);
// clang-format on
#else

#ifndef LMP_FIX_MCA_BONDS_H
#define LMP_FIX_MCA_BONDS_H

#include "fix.h"

namespace LAMMPS_NS {

// Portable text form of the atom_style mca bond lists in data files:
// write_data writes an "N mca bonds" header line and an "MCA Bonds" section,
// read_data reads them with:  read_data FILE fix MCA_BONDS "mca bonds" "MCA Bonds"
// atom_style mca creates this fix with ID MCA_BONDS; the bond lists themselves live in the
// atom style, so the fix holds no per-atom state of its own.  It also keeps the two entries of
// every bond equal (mirror_histories) before atoms migrate: as the first fix with a
// pre_exchange step, before fixes that reorder atoms there (fix balance, evaporate).
class FixMCABonds : public Fix {
 public:
  static constexpr const char *DEFAULT_ID = "MCA_BONDS";
  static constexpr const char *HEADER_KEYWORD = "mca bonds";
  static constexpr const char *SECTION_KEYWORD = "MCA Bonds";

  FixMCABonds(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override { mirror_histories(); }
  void min_pre_exchange() override { mirror_histories(); }
  void post_run() override { mirror_histories(); }
  // pair_style mca advances the histories of a pair in one of its two entries: bring the
  // other up to date before atoms move or are written (restart: atom_style mca calls it)
  void mirror_histories();

  void read_data_header(char *) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;
  void write_data_header(FILE *, int) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;

 private:
  bigint nentries_header;         // entry count announced by the data file header
  bigint nentries_written;        // entry count this fix wrote into a data file header
  bigint nentries_counted = 0;    // entry count of the data file being written
  long count_offset = -1;         // rank 0: file position of a header count to fill in
  static constexpr int COUNT_WIDTH = 20;
  class AtomVecMCA *avec_mca;

  bigint count_entries();
  void read_entry(const char *line, tagint id_offset, int &nmatched, tagint *bad_tag);

  // the bond lists as a whole, after they were read: every pair listed by both atoms with the
  // same state and r0 and mirrored histories (a rendezvous on the pair's smaller atom ID)
  void check_lists();
  static int check_pairs(int, char *, int &, int *&, char *&, void *);
  bigint nproblems = 0;             // pairs that failed the check (this rank, in check_pairs)
  tagint problem[3] = {0, 0, 0};    // the first of them: atom, partner, kind
};

}    // namespace LAMMPS_NS

#endif
#endif
