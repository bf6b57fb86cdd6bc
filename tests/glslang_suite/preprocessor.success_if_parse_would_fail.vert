int x() {
  something that shouldnt compile;
}

