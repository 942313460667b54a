// Not a synthesizability example: a plain syntax error. Used to prove that --expect
// does not accept a failure for an unrelated reason (rule compile-error fires instead).
int broken(int x) { return x + ; }
