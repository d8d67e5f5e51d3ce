#: }
,raffic:
 # Standalone#: }
traffic:
  - nod all
    byte3pe_hzicjamme# Standaloneicjammersnod - n—od all
   eyt bspe_hz:l