#endif
#endif
#endif
#endif
#endif
#endif
#endif

#if
#else
