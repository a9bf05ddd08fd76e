# laplace (issue 5): the pressure jump of the disc relaxed to rest
run_decks laplace inputs/microsph/laplace.txt &&
  measure laplace laplace "$out/laplace/laplace" "$out/laplace" && plot laplace
