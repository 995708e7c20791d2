/* One AA sample's id into a Cryptomatte kind's ranks (addon/core/cryptomatte.py), as Cycles'
 * film_write_cryptomatte_slots: the sample's weight goes to the rank that holds its id, else
 * to the first empty one; an id met when every rank is taken adds its weight to the last rank
 * (kernel/film/cryptomatte_passes.h does so: the coverages still sum to the pixel's). The rank
 * is then moved up past those of less coverage, so the ranks stay sorted by falling coverage
 * (what Cycles sorts once at the end; sorting 960 x 540 x 6 ranks on the CPU took 0.38 s a
 * kind). Ranks are (id, coverage) pairs, two a texture. main() is generated for the kinds one
 * draw serves (surface/cryptomatte_pass.py): each reads its ranks, calls this, writes them. */
void add_to_ranks(float id,
                  inout float rank_id[LUCENT_CRYPTO_RANKS],
                  inout float rank_coverage[LUCENT_CRYPTO_RANKS])
{
  /* Loops of a constant count without an early exit, so the compiler unrolls them and every
   * rank stays in a register: the loop that stopped at the rank it placed the id in indexed
   * the ranks at run time, which llvmpipe does through memory (the batch's ranks pass took
   * 148 ms at 960 x 540 with three kinds of six ranks). The same additions and swaps in the
   * same order: the ranks are the same bits. */
  uint id_bits = floatBitsToUint(id);
  int placed = LUCENT_CRYPTO_RANKS - 1; /* every rank taken: the last one */
  bool found = false;
  for (int k = 0; k < LUCENT_CRYPTO_RANKS; k++) {
    bool here = !found && (rank_coverage[k] == 0.0 || floatBitsToUint(rank_id[k]) == id_bits);
    if (here) {
      rank_id[k] = id;
      rank_coverage[k] += sample_weight;
      placed = k;
    }
    found = found || here;
  }
  if (!found) {
    rank_coverage[LUCENT_CRYPTO_RANKS - 1] += sample_weight;
  }
  for (int k = LUCENT_CRYPTO_RANKS - 1; k > 0; k--) {
    if (k == placed && rank_coverage[k] > rank_coverage[k - 1]) {
      float moved_id = rank_id[k], moved_coverage = rank_coverage[k];
      rank_id[k] = rank_id[k - 1];
      rank_coverage[k] = rank_coverage[k - 1];
      rank_id[k - 1] = moved_id;
      rank_coverage[k - 1] = moved_coverage;
      placed = k - 1;
    }
  }
}
