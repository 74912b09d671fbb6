# Sourced by run_loading_accuracy_weak.sh and run_loading_ensemble.sh: builds the specimen
# of one material file, size and seed (Rmin 0.27 mm) by `bpm2d run` into
# $out/<material>/specimen_<size>_s<seed>/specimen.h5, so that the bench reloads it and
# stays within its layer. Needs $bin, $src and $out.
build_weak_specimen() {
  local mat=$1 size=$2 seed=$3 dir=$out/$1/specimen_$2_s$3
  mkdir -p "$dir"
  {
    printf '[specimen]\nshape = "rectangle"\nwidth = "%s mm"\nheight = "%s mm"\nparticle_size = "0.27 mm"\n' \
      "${size%x*}" "${size#*x}"
    printf '[test]\nkind = "none"\n[run]\nsteps = 0\nseed = %s\nthreads = 1\n[output]\nframes = 0\npictures = false\n' "$seed"
    grep -v '^#' "$src/specimens/materials/$mat.toml"
  } > "$dir/specimen.toml"
  "$bin/bpm2d" run "$dir/specimen.toml" --out "$dir/genesis" --overwrite --quiet --checkpoint "$dir/specimen.h5"
}
