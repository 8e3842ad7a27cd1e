# Sourced by run_stiff_scene.sh and run_stiff_scene_n32.sh (they set EXE, OUT and base=(scene args)):
# run NAME SETTINGS... runs one configuration into OUT/NAME unless it is done, keeping the light files.
run() {
  local name=$1; shift
  [ -f "$OUT/$name/summary.json" ] && { echo "  $name: done"; return; }
  echo "  $name"
  "$EXE" shear "${base[@]}" "$@" --out "$OUT/$name" -q --no-plot > "$OUT/$name.log" 2>&1 || echo "  $name: exit $?"
  rm -rf "$OUT/$name/snapshots" "$OUT/$name/checkpoint.bin" "$OUT/$name"/*.pvd "$OUT/$name"/*.png
}
