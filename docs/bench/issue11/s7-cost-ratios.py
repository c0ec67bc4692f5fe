import json,sys,statistics as st
for f in sys.argv[1:]:
    d=json.load(open(f))
    paths={p['name']:p for p in d['paths']}
    for name,p in paths.items():
        if '[' in name: continue
        q=paths[name+' [one ray]']
        fr4=p['frames']; fr1=q['frames']
        g4=[x['gpu_ms'] for x in fr4]; g1=[x['gpu_ms'] for x in fr1]
        c4=[x['pass_ms']['composite'] for x in fr4]
        c1=[x['pass_ms']['composite'] for x in fr1]
        r=[a/b for a,b in zip(g4,g1)]
        print(f"{name}: node ms/frame 4 rays med {st.median(g4):.1f} [{', '.join('%.1f'%x for x in g4)}]; 1 ray med {st.median(g1):.1f} [{', '.join('%.1f'%x for x in g1)}]; ratio per frame med {st.median(r):.2f} (sum {sum(g4)/sum(g1):.2f}); composite 4: med {st.median(c4):.1f}, 1: med {st.median(c1):.1f}")
