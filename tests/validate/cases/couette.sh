# couette (issue 16): start-up of plane Couette flow, a plate (the moving
# ceiling) over fluid at rest on a fixed floor, x-periodic, 20 x 40
# particles, against the series solution, over every snapshot
run_decks couette inputs/thesis/couette/couette.txt &&
  measure couette couette "$out/couette/couette" "$out/couette" &&
  plot couette
