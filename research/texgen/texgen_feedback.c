#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <immintrin.h>
static float rsqa(float x){return _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x)));}
static float rsqn(float a){float x0=rsqa(a); return 0.5f*x0*(3.0f-a*x0*x0);}
static float rsqn2(float a){float x0=rsqa(a); return (0.5f*x0)*(3.0f-(a*x0)*x0);}
static unsigned bitsOf(float f){unsigned u; memcpy(&u,&f,4); return u;}
static float rsq(float x){return 1.0f/sqrtf(fabsf(x));}
static float dp3(const float*a,const float*b){return (a[2]*b[2]+a[1]*b[1])+a[0]*b[0];}
int main(int argc,char**argv){
  /* ./probe [reflection]: the sphere map (default) or the reflection map's s and t */
  const int refl = argc > 1 && !strcmp(argv[1], "reflection");
  const GLenum gen = refl ? GL_REFLECTION_MAP : GL_SPHERE_MAP;
  int N = 20000;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA,0,0,0,NULL);
  static unsigned char buf[64*64*4];
  OSMesaMakeCurrent(ctx,buf,GL_UNSIGNED_BYTE,64,64);
  unsigned char tex[16]={0};
  glTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,2,2,0,GL_RGBA,GL_UNSIGNED_BYTE,tex);
  glTexParameteri(GL_TEXTURE_2D,GL_TEXTURE_MIN_FILTER,GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexGeni(GL_S,GL_TEXTURE_GEN_MODE,gen);
  glTexGeni(GL_T,GL_TEXTURE_GEN_MODE,gen);
  glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T);
  float *fbuf = malloc(sizeof(float)*N*12);
  float (*in)[6] = malloc(sizeof(float)*6*N);
  srand(5);
  for(int i=0;i<N;i++){ for(int k=0;k<6;k++) in[i][k]=(float)(rand()/(double)RAND_MAX*2.4-1.2); in[i][2]=-fabsf(in[i][2])*0.4f-0.1f; }
  glFeedbackBuffer(N*12, GL_3D_COLOR_TEXTURE, fbuf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  for(int i=0;i<N;i++){ glNormal3fv(in[i]+3); glVertex3fv(in[i]); }
  glEnd();
  int n = glRenderMode(GL_RENDER);
  int bad[2]={0,0}, cnt=0;
  for(int p=0,i=0;p<n && i<N;i++){
    if (fabsf(in[i][0])>1||fabsf(in[i][1])>1||fabsf(in[i][2])>1) continue;
    if (fbuf[p]!=GL_POINT_TOKEN){printf("token %f\n",fbuf[p]);return 1;}
    float s=fbuf[p+8], t=fbuf[p+9]; p+=12;
    /* model */
    float e[3]={in[i][0],in[i][1],in[i][2]}, nn[3]={in[i][3],in[i][4],in[i][5]};
    float sc=rsq(dp3(e,e)); float u[3]={e[0]*sc,e[1]*sc,e[2]*sc};
    float nu=dp3(nn,u); nu=nu+nu; float r[3]; for(int c=0;c<3;c++) r[c]=(-nu)*nn[c]+u[c];
    float pp[3]={r[0],r[1],((-nu)*nn[2]+1.0f)+u[2]}; float d=dp3(pp,pp); float invm=rsq(d)*0.5f;
    int V=atoi(getenv("V")?getenv("V"):"0");
    if(V==1){ } 
    float ms=r[0]*invm+0.5f, mt=r[1]*invm+0.5f;
    if(V==1){ms=fmaf(r[0],invm,0.5f); mt=fmaf(r[1],invm,0.5f);}
    if(V==2){float q=rsq(d); ms=(r[0]*q+1.0f)*0.5f; mt=(r[1]*q+1.0f)*0.5f;}
    if(V==3){d=fmaf(pp[0],pp[0],fmaf(pp[1],pp[1],pp[2]*pp[2])); invm=rsq(d)*0.5f; ms=r[0]*invm+0.5f; mt=r[1]*invm+0.5f;}
    if(V==4){d=fmaf(pp[2],pp[2],fmaf(pp[1],pp[1],pp[0]*pp[0])); invm=rsq(d)*0.5f; ms=r[0]*invm+0.5f; mt=r[1]*invm+0.5f;}
    if(V==6){invm=rsqn(d)*0.5f; ms=r[0]*invm+0.5f; mt=r[1]*invm+0.5f;}
    if(V==7){invm=rsqn2(d)*0.5f; ms=r[0]*invm+0.5f; mt=r[1]*invm+0.5f;}
    if(V==8){invm=rsqa(d)*0.5f; ms=r[0]*invm+0.5f; mt=r[1]*invm+0.5f;}
    if(refl){ms=r[0]; mt=r[1];}
    if(V==5){float e2[3]={in[i][0],in[i][1],in[i][2]}; (void)e2; ms=r[0]*invm+0.5f;}

    cnt++;
    if (bitsOf(ms)!=bitsOf(s)) { if (bad[0]<5) printf("d=%a s mismatch",d); if (bad[0]<5) printf(" i=%d mesa %a model %a r=%a,%a,%a invm %a\n",i,s,ms,r[0],r[1],r[2],invm); bad[0]++; }
    if (bitsOf(mt)!=bitsOf(t)) bad[1]++;
  }
  printf("points %d: s mismatches %d, t mismatches %d\n",cnt,bad[0],bad[1]);
  return 0;
}
